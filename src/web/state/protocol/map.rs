//! The curve map's messages as numbers ([`super::pack`]): its work
//! (`bslip::schedule::MapWork`: coarse cells, segments, halves of curves
//! to trace, fine cells) and the answers (`bslip::schedule::MapAnswer`), every field
//! kept, so that the page's curves are the worker's to the last bit.

use super::pack::{Pack, Reader};
use bslip::model::studies::continuation::{
    CellJob, CoarseCell, CurveEnd, CurveHalf, CurvePoint, SegmentJob, Way,
};
use bslip::model::studies::scan::{Cell, CellClass, CellSource};
use bslip::schedule::curves::{MapAnswer, MapCoarse, MapWork, TraceJob};

impl Pack for CellJob {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.alpha_deg, self.k]);
        self.index.0.pack(out);
        self.index.1.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(CellJob {
            alpha_deg: r.num()?,
            k: r.num()?,
            index: (Pack::unpack(r)?, Pack::unpack(r)?),
        })
    }
}

impl Pack for SegmentJob {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.alpha_deg, self.k]);
        self.state.pack(out);
        self.param.pack(out);
        self.to.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(SegmentJob {
            alpha_deg: r.num()?,
            k: r.num()?,
            state: Pack::unpack(r)?,
            param: Pack::unpack(r)?,
            to: r.num()?,
        })
    }
}

impl Pack for CellClass {
    fn pack(&self, out: &mut Vec<f64>) {
        let (code, peaks, symmetric) = match *self {
            CellClass::None => (0, 0, false),
            CellClass::Walking { peaks, symmetric } => (1, peaks, symmetric),
            CellClass::Running => (2, 0, false),
            CellClass::WalkingAndRunning { peaks, symmetric } => (3, peaks, symmetric),
        };
        out.push(code as f64);
        peaks.pack(out);
        symmetric.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let code = r.whole(3.0)?;
        let (peaks, symmetric) = (usize::unpack(r)?, bool::unpack(r)?);
        Some(match code {
            0 => CellClass::None,
            1 => CellClass::Walking { peaks, symmetric },
            2 => CellClass::Running,
            _ => CellClass::WalkingAndRunning { peaks, symmetric },
        })
    }
}

impl Pack for Cell {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.alpha_deg, self.k, self.energy]);
        self.class.pack(out);
        self.peaks.pack(out);
        self.symmetric.pack(out);
        self.stable.pack(out);
        for v in [
            self.dx,
            self.y,
            self.max_abs_eigenvalue,
            self.speed,
            self.vertical_excursion,
            self.running_y,
        ] {
            v.pack(out);
        }
        (self.found_by == CellSource::Search).pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let [alpha_deg, k, energy] = <[f64; 3]>::unpack(r)?;
        let class = Pack::unpack(r)?;
        let peaks = Pack::unpack(r)?;
        let symmetric = Pack::unpack(r)?;
        let stable = Pack::unpack(r)?;
        let mut v = [None; 6];
        for x in &mut v {
            *x = Pack::unpack(r)?;
        }
        let found_by = if bool::unpack(r)? {
            CellSource::Search
        } else {
            CellSource::Continuation
        };
        Some(Cell {
            alpha_deg,
            k,
            energy,
            class,
            peaks,
            symmetric,
            stable,
            dx: v[0],
            y: v[1],
            max_abs_eigenvalue: v[2],
            speed: v[3],
            vertical_excursion: v[4],
            found_by,
            running_y: v[5],
        })
    }
}

impl Pack for MapCoarse {
    fn pack(&self, out: &mut Vec<f64>) {
        self.cell.job.pack(out);
        self.cell.fixed_points.pack(out);
        self.cell.class.pack(out);
        self.scan.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(MapCoarse {
            cell: CoarseCell {
                job: Pack::unpack(r)?,
                fixed_points: Pack::unpack(r)?,
                class: Pack::unpack(r)?,
            },
            scan: Pack::unpack(r)?,
        })
    }
}

impl Pack for CurvePoint {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.alpha_deg, self.k]);
        self.dx.pack(out);
        self.y.pack(out);
        self.eigenvalues.pack(out);
        self.bounds_stability.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(CurvePoint {
            alpha_deg: r.num()?,
            k: r.num()?,
            dx: Pack::unpack(r)?,
            y: Pack::unpack(r)?,
            eigenvalues: Pack::unpack(r)?,
            bounds_stability: Pack::unpack(r)?,
        })
    }
}

impl Pack for CurveEnd {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            CurveEnd::Window => out.push(0.0),
            CurveEnd::Grazes { cause } => {
                out.push(1.0);
                cause.pack(out);
            }
            CurveEnd::Meets { plus_one } => {
                out.push(2.0);
                plus_one.pack(out);
            }
            CurveEnd::Turns => out.push(3.0),
            CurveEnd::Closed => out.push(4.0),
            CurveEnd::PointLimit => out.push(5.0),
            CurveEnd::Lost => out.push(6.0),
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(6.0)? {
            0 => CurveEnd::Window,
            1 => CurveEnd::Grazes {
                cause: Pack::unpack(r)?,
            },
            2 => CurveEnd::Meets {
                plus_one: Pack::unpack(r)?,
            },
            3 => CurveEnd::Turns,
            4 => CurveEnd::Closed,
            5 => CurveEnd::PointLimit,
            _ => CurveEnd::Lost,
        })
    }
}

impl Pack for CurveHalf {
    fn pack(&self, out: &mut Vec<f64>) {
        self.seed.pack(out);
        self.points.pack(out);
        self.end.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(CurveHalf {
            seed: Pack::unpack(r)?,
            points: Pack::unpack(r)?,
            end: Pack::unpack(r)?,
        })
    }
}

impl Pack for TraceJob {
    fn pack(&self, out: &mut Vec<f64>) {
        self.seed.pack(out);
        out.push(match self.way {
            Way::Forward => 0.0,
            Way::Backward => 1.0,
        });
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(TraceJob {
            seed: Pack::unpack(r)?,
            way: match r.whole(1.0)? {
                0 => Way::Forward,
                _ => Way::Backward,
            },
        })
    }
}

impl Pack for MapWork {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            MapWork::Coarse(v) => {
                out.push(0.0);
                v.pack(out);
            }
            MapWork::Segments(v) => {
                out.push(1.0);
                v.pack(out);
            }
            MapWork::Traces(v) => {
                out.push(2.0);
                v.pack(out);
            }
            MapWork::Cells { cells, hints } => {
                out.push(3.0);
                cells.pack(out);
                hints.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(3.0)? {
            0 => MapWork::Coarse(Pack::unpack(r)?),
            1 => MapWork::Segments(Pack::unpack(r)?),
            2 => MapWork::Traces(Pack::unpack(r)?),
            _ => MapWork::Cells {
                cells: Pack::unpack(r)?,
                hints: Pack::unpack(r)?,
            },
        })
    }
}

impl Pack for MapAnswer {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            MapAnswer::Coarse(v) => {
                out.push(0.0);
                v.pack(out);
            }
            MapAnswer::Segments(v) => {
                out.push(1.0);
                v.pack(out);
            }
            MapAnswer::Traces(v) => {
                out.push(2.0);
                v.pack(out);
            }
            MapAnswer::Cells(v) => {
                out.push(3.0);
                v.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(3.0)? {
            0 => MapAnswer::Coarse(Pack::unpack(r)?),
            1 => MapAnswer::Segments(Pack::unpack(r)?),
            2 => MapAnswer::Traces(Pack::unpack(r)?),
            _ => MapAnswer::Cells(Pack::unpack(r)?),
        })
    }
}
