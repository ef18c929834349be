//! Messages as flat lists of numbers: [`Pack`] writes a value as `f64`s
//! and reads it back, checking every number it reads (a whole number in
//! its range, a tag among its variants, a list as long as it says), so that anything that is not a packed value is `None`, never a
//! panic or a guess.
//!
//! Every number travels exactly (a `Float64Array` between page and
//! worker). The layouts: a struct is its fields in order; `Option<T>` is 0,
//! or 1 then the value; a list is its length then its items; a string its
//! length in characters then each character's code point; `Result<T,
//! String>` is 1 then the value, or 0 then the message.
//!
//! (The page packs by hand because serde's derived code for these types
//! and serde_json's for them cost the page's wasm 33 kB gzip:
//! docs/performance.md.)

use bslip::model::maps::fixed_points::{FixedPoint, FoundBy};
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::maps::linalg::Complex;
use bslip::model::plant::params::{Body, ParamSpec};
use bslip::model::studies::analysis::{Analysis, GaitSummary, StancePattern};
use bslip::model::studies::report::ParamsReport;
use bslip::model::studies::scan::{Axis, Guess, ScanGrid};

/// The largest whole number a message carries (ids, indices, counts).
pub const MAX_WHOLE: f64 = u32::MAX as f64;

/// A value as numbers, and back.
pub trait Pack: Sized {
    /// Appends the value to `out`.
    fn pack(&self, out: &mut Vec<f64>);
    /// The value at the reader's position, or None if the numbers there
    /// are not one.
    fn unpack(r: &mut Reader) -> Option<Self>;
}

/// Reads packed values from a list of numbers, front to back.
pub struct Reader<'a> {
    v: &'a [f64],
    k: usize,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `v`.
    pub fn new(v: &'a [f64]) -> Reader<'a> {
        Reader { v, k: 0 }
    }

    /// The next number.
    pub fn num(&mut self) -> Option<f64> {
        let x = *self.v.get(self.k)?;
        self.k += 1;
        Some(x)
    }

    /// The next `n` numbers.
    pub fn nums(&mut self, n: usize) -> Option<&'a [f64]> {
        let s = self.v.get(self.k..self.k.checked_add(n)?)?;
        self.k += n;
        Some(s)
    }

    /// The next number, a whole number in `0..=max`.
    pub fn whole(&mut self, max: f64) -> Option<usize> {
        let x = self.num()?;
        (x.fract() == 0.0 && (0.0..=max).contains(&x)).then_some(x as usize)
    }

    /// How many numbers are left.
    pub fn left(&self) -> usize {
        self.v.len() - self.k
    }
}

/// `t` as numbers.
pub fn write<T: Pack>(t: &T) -> Vec<f64> {
    let mut out = Vec::new();
    t.pack(&mut out);
    out
}

/// The `T` packed in `v`: the value, and nothing after it; None if `v` is
/// not one.
pub fn read<T: Pack>(v: &[f64]) -> Option<T> {
    let mut r = Reader::new(v);
    let t = T::unpack(&mut r)?;
    (r.left() == 0).then_some(t)
}

impl Pack for f64 {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(*self);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        r.num()
    }
}

impl Pack for bool {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(if *self { 1.0 } else { 0.0 });
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(r.whole(1.0)? == 1)
    }
}

impl Pack for u32 {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(r.whole(MAX_WHOLE)? as u32)
    }
}

impl Pack for usize {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        r.whole(MAX_WHOLE)
    }
}

impl Pack for String {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(self.chars().count() as f64);
        out.extend(self.chars().map(|c| c as u32 as f64));
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let n = r.whole(MAX_WHOLE)?;
        (0..n)
            .map(|_| char::from_u32(r.whole(char::MAX as u32 as f64)? as u32))
            .collect()
    }
}

impl<T: Pack> Pack for Option<T> {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            None => out.push(0.0),
            Some(t) => {
                out.push(1.0);
                t.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        match r.whole(1.0)? {
            0 => Some(None),
            _ => Some(Some(T::unpack(r)?)),
        }
    }
}

impl<T: Pack> Pack for Vec<T> {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(self.len() as f64);
        for t in self {
            t.pack(out);
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        // (A loop: `collect` into `Option<Vec<T>>` is more code per type.)
        let n = r.whole(MAX_WHOLE)?;
        let mut v = Vec::new();
        for _ in 0..n {
            v.push(T::unpack(r)?);
        }
        Some(v)
    }
}

impl<T: Pack> Pack for Box<T> {
    fn pack(&self, out: &mut Vec<f64>) {
        (**self).pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        T::unpack(r).map(Box::new)
    }
}

impl<T: Pack> Pack for Result<T, String> {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            Ok(t) => {
                out.push(1.0);
                t.pack(out);
            }
            Err(e) => {
                out.push(0.0);
                e.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        match r.whole(1.0)? {
            1 => Some(Ok(T::unpack(r)?)),
            _ => Some(Err(String::unpack(r)?)),
        }
    }
}

impl<const N: usize> Pack for [f64; N] {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        r.nums(N)?.try_into().ok()
    }
}

impl Pack for (f64, f64) {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.0, self.1]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some((r.num()?, r.num()?))
    }
}

impl Pack for Complex {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.re, self.im]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(Complex {
            re: r.num()?,
            im: r.num()?,
        })
    }
}

impl Pack for Gait {
    fn pack(&self, out: &mut Vec<f64>) {
        (*self == Gait::Running).pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match bool::unpack(r)? {
            false => Gait::Walking,
            true => Gait::Running,
        })
    }
}

impl Pack for GaitChoice {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(match self {
            GaitChoice::Walking => 0.0,
            GaitChoice::Running => 1.0,
            GaitChoice::Both => 2.0,
        });
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(2.0)? {
            0 => GaitChoice::Walking,
            1 => GaitChoice::Running,
            _ => GaitChoice::Both,
        })
    }
}

impl Pack for FoundBy {
    fn pack(&self, out: &mut Vec<f64>) {
        out.push(match self {
            FoundBy::NewtonFromSeed => 0.0,
            FoundBy::NewtonFromIterate => 1.0,
            FoundBy::NewtonFromGuess => 2.0,
            FoundBy::Bracket => 3.0,
        });
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(3.0)? {
            0 => FoundBy::NewtonFromSeed,
            1 => FoundBy::NewtonFromIterate,
            2 => FoundBy::NewtonFromGuess,
            _ => FoundBy::Bracket,
        })
    }
}

impl Pack for ParamSpec {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[
            self.alpha0_deg,
            self.stiffness,
            self.energy,
            self.mass,
            self.leg_length,
            self.gravity,
        ]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let [alpha0_deg, stiffness, energy, mass, leg_length, gravity] = <[f64; 6]>::unpack(r)?;
        Some(ParamSpec {
            alpha0_deg,
            stiffness,
            energy,
            mass,
            leg_length,
            gravity,
        })
    }
}

impl Pack for ParamsReport {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[
            self.alpha_deg,
            self.k,
            self.energy,
            self.mass,
            self.leg_length,
            self.gravity,
            self.k_hat,
            self.energy_hat,
        ]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let [alpha_deg, k, energy, mass, leg_length, gravity, k_hat, energy_hat] =
            <[f64; 8]>::unpack(r)?;
        Some(ParamsReport {
            alpha_deg,
            k,
            energy,
            mass,
            leg_length,
            gravity,
            k_hat,
            energy_hat,
        })
    }
}

impl Pack for Axis {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.from, self.to, self.step]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let [from, to, step] = <[f64; 3]>::unpack(r)?;
        Some(Axis { from, to, step })
    }
}

/// A grid is checked as it is read (`ScanGrid::with_body`): an invalid
/// one is None.
impl Pack for ScanGrid {
    fn pack(&self, out: &mut Vec<f64>) {
        self.alpha().pack(out);
        self.k().pack(out);
        self.energy().pack(out);
        let b = self.body();
        out.extend_from_slice(&[b.mass, b.leg_length, b.gravity]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let (alpha, k, energy) = (Axis::unpack(r)?, Axis::unpack(r)?, Axis::unpack(r)?);
        let [mass, leg_length, gravity] = <[f64; 3]>::unpack(r)?;
        let body = Body {
            mass,
            leg_length,
            gravity,
        };
        ScanGrid::with_body(alpha, k, energy, body).ok()
    }
}

impl Pack for Guess {
    fn pack(&self, out: &mut Vec<f64>) {
        self.walking.pack(out);
        self.running.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(Guess {
            walking: Vec::unpack(r)?,
            running: Vec::unpack(r)?,
        })
    }
}

impl Pack for FixedPoint {
    fn pack(&self, out: &mut Vec<f64>) {
        self.gait.pack(out);
        self.dx.pack(out);
        self.y.pack(out);
        self.eigenvalues.pack(out);
        self.eigenvectors.pack(out);
        self.max_abs_eigenvalue.pack(out);
        self.stable.pack(out);
        self.residual.pack(out);
        self.found_by.pack(out);
        self.seeds.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(FixedPoint {
            gait: Pack::unpack(r)?,
            dx: Pack::unpack(r)?,
            y: Pack::unpack(r)?,
            eigenvalues: Pack::unpack(r)?,
            eigenvectors: Pack::unpack(r)?,
            max_abs_eigenvalue: Pack::unpack(r)?,
            stable: Pack::unpack(r)?,
            residual: Pack::unpack(r)?,
            found_by: Pack::unpack(r)?,
            seeds: Pack::unpack(r)?,
        })
    }
}

impl Pack for GaitSummary {
    fn pack(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[
            self.speed,
            self.step_length,
            self.step_time,
            self.double_support_time,
            self.duty_factor,
        ]);
        self.peaks.pack(out);
        self.symmetric.pack(out);
        out.extend_from_slice(&[
            self.recovery_percent,
            self.vertical_excursion,
            self.peak_ratio,
        ]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let [speed, step_length, step_time, double_support_time, duty_factor] =
            <[f64; 5]>::unpack(r)?;
        let (peaks, symmetric) = (usize::unpack(r)?, bool::unpack(r)?);
        let [recovery_percent, vertical_excursion, peak_ratio] = <[f64; 3]>::unpack(r)?;
        Some(GaitSummary {
            speed,
            step_length,
            step_time,
            double_support_time,
            duty_factor,
            peaks,
            symmetric,
            recovery_percent,
            vertical_excursion,
            peak_ratio,
        })
    }
}

impl Pack for StancePattern {
    fn pack(&self, out: &mut Vec<f64>) {
        for s in [
            &self.percent,
            &self.time,
            &self.fx,
            &self.fy,
            &self.dy,
            &self.d_ek_x,
            &self.d_ep,
            &self.pendulum_dy,
        ] {
            s.pack(out);
        }
        self.double_support.pack(out);
        self.stance_time.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(StancePattern {
            percent: Pack::unpack(r)?,
            time: Pack::unpack(r)?,
            fx: Pack::unpack(r)?,
            fy: Pack::unpack(r)?,
            dy: Pack::unpack(r)?,
            d_ek_x: Pack::unpack(r)?,
            d_ep: Pack::unpack(r)?,
            pendulum_dy: Pack::unpack(r)?,
            double_support: Pack::unpack(r)?,
            stance_time: Pack::unpack(r)?,
        })
    }
}

impl Pack for Analysis {
    fn pack(&self, out: &mut Vec<f64>) {
        self.pattern.pack(out);
        self.summary.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(Analysis {
            pattern: Pack::unpack(r)?,
            summary: Pack::unpack(r)?,
        })
    }
}
