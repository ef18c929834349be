//! Frame timing, published as `window.bslipPerf` for the browser tests and
//! for anyone curious (medians over the last frames).

use super::dom;
use crate::panels::domains::DomainTimes;
use crate::panels::return_map::BasinTimes;
use std::collections::VecDeque;
use wasm_bindgen::JsValue;

const KEEP: usize = 600;

/// Appends `v` to `series`, keeping its last [`KEEP`] values.
fn keep(series: &mut VecDeque<f64>, v: f64) {
    series.push_back(v);
    while series.len() > KEEP {
        series.pop_front();
    }
}

/// Frame-time statistics.
#[derive(Default)]
pub struct Perf {
    /// Each frame's time from the frame's start (the rAF time) to the end
    /// of the page's callback: the wait before the callback ran (the
    /// browser's work, worker replies) and the callback itself.
    work: VecDeque<f64>,
    /// Each frame's callback alone, from its first line to its last: the
    /// page's own work, published as `ownMedianMs`.
    own: VecDeque<f64>,
    intervals: VecDeque<f64>,
    last_start: Option<f64>,
    first_frame_ms: Option<f64>,
    frames: u64,
    /// Time the worker took for the last analysis (ms).
    pub worker_ms: Option<f64>,
    stage: VecDeque<f64>,
    plots: VecDeque<f64>,
    /// Time of the map to its coarse picture and to full resolution.
    pub map: DomainTimes,
    /// Time of the return map's basin to its first picture and to full resolution.
    pub basin: BasinTimes,
    /// Redraws of the return map's canvas (ms).
    returnmap: VecDeque<f64>,
    /// Work of the frames that did not redraw the stance pattern (ms):
    /// the frames of the animation and of the maps filling, without the
    /// one plotters redraw that follows each new fixed point.
    plain: VecDeque<f64>,
    /// The longest time of named parts of a frame since the last reset (ms).
    part_max: Vec<(&'static str, f64)>,
    /// The draws of each panel since the last reset: their times (ms),
    /// published as `{part}DrawsMedianMs` and their count as `{part}Draws`.
    draws: Vec<(&'static str, VecDeque<f64>, u64)>,
    /// The total time of each named part since the last reset (ms), and
    /// the frames and their work since then: `{part}PerFrameMs` is the
    /// part's share of the mean frame (`workMeanMs`).
    part_sum: Vec<(&'static str, f64)>,
    sum_frames: u64,
    sum_work: f64,
}

/// The largest of `v` (NaN when empty).
fn max(v: &VecDeque<f64>) -> f64 {
    v.iter().copied().fold(f64::NAN, f64::max)
}

/// `v` in ascending order (NaN last), by the browser's numeric sort of a
/// `Float64Array`: Rust's sort of f64 is about 5 kB of the page's wasm
/// (the transfer bar, docs/performance.md), for statistics only.
pub fn sorted(v: &[f64]) -> Vec<f64> {
    js_sys::Float64Array::new_from_slice(v).to_sorted().to_vec()
}

fn median(v: &VecDeque<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let s = sorted(&v.iter().copied().collect::<Vec<f64>>());
    s[s.len() / 2]
}

/// The `q` quantile (0–1) of `v` (NaN when empty).
fn quantile(v: &VecDeque<f64>, q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let s = sorted(&v.iter().copied().collect::<Vec<f64>>());
    s[((s.len() - 1) as f64 * q).round() as usize]
}

impl Perf {
    /// Records a frame that started at `start` (ms) and ended `work` ms
    /// later, of which its callback took `own` ms.
    pub fn record(&mut self, start: f64, work: f64, own: f64) {
        // A test hook: `window.bslipPerfReset = true` starts the statistics
        // afresh at this frame (e.g. when a basin starts filling).
        let w = dom::window();
        let key = JsValue::from_str("bslipPerfReset");
        if js_sys::Reflect::get(&w, &key).is_ok_and(|v| v.is_truthy()) {
            let _ = js_sys::Reflect::set(&w, &key, &JsValue::FALSE);
            self.reset();
            self.returnmap.clear();
            self.plain.clear();
            self.part_max.clear();
            self.draws.clear();
            self.part_sum.clear();
            (self.sum_frames, self.sum_work) = (0, 0.0);
        }
        if let Some(prev) = self.last_start {
            keep(&mut self.intervals, start - prev);
        }
        self.last_start = Some(start);
        keep(&mut self.work, work);
        keep(&mut self.own, own);
        if self.first_frame_ms.is_none() {
            // performance.now() counts from the navigation's start.
            self.first_frame_ms = Some(start + work);
        }
        self.frames += 1;
        self.sum_frames += 1;
        self.sum_work += work;
        if self.frames % 30 == 1 {
            self.publish();
        }
    }

    /// Records that panel `name`'s update took `ms` (`{name}UpdateMaxMs`).
    pub fn update_part(&mut self, name: &'static str, ms: f64) {
        let part = match name {
            "stage" => "stageUpdate",
            "plots" => "plotsUpdate",
            "pattern" => "patternUpdate",
            "map" => "mapUpdate",
            "returnmap" => "returnmapUpdate",
            _ => "panelUpdate",
        };
        self.part(part, ms);
    }

    /// Records that panel `name` was drawn in `ms`: its largest time
    /// (`stageMaxMs`, …, `returnmapDrawMaxMs`) and, for the stage, the
    /// live plots and the return map, the medians.
    pub fn draw_part(&mut self, name: &'static str, ms: f64) {
        let (part, series) = match name {
            "stage" => ("stage", Some(&mut self.stage)),
            "plots" => ("plots", Some(&mut self.plots)),
            "returnmap" => ("returnmapDraw", Some(&mut self.returnmap)),
            "pattern" => ("pattern", None),
            "map" => ("map", None),
            "branches" => ("branches", None),
            _ => ("panel", None),
        };
        if let Some(v) = series {
            keep(v, ms);
        }
        let at = match self.draws.iter().position(|(n, ..)| *n == part) {
            Some(at) => at,
            None => {
                self.draws.push((part, VecDeque::new(), 0));
                self.draws.len() - 1
            }
        };
        let (_, times, count) = &mut self.draws[at];
        keep(times, ms);
        *count += 1;
        self.part(part, ms);
    }

    /// Records that part `name` of a frame took `ms`.
    pub fn part(&mut self, name: &'static str, ms: f64) {
        match self.part_max.iter_mut().find(|(n, _)| *n == name) {
            Some((_, m)) => *m = m.max(ms),
            None => self.part_max.push((name, ms)),
        }
        match self.part_sum.iter_mut().find(|(n, _)| *n == name) {
            Some((_, t)) => *t += ms,
            None => self.part_sum.push((name, ms)),
        }
    }

    /// Records the work of a frame that did not redraw the stance pattern.
    pub fn plain(&mut self, ms: f64) {
        keep(&mut self.plain, ms);
    }

    /// Forgets the statistics (e.g. when a test starts measuring).
    pub fn reset(&mut self) {
        self.work.clear();
        self.own.clear();
        self.intervals.clear();
        self.last_start = None;
    }

    /// Publishes `window.bslipPerf` now (also done every 30 frames).
    pub fn publish(&self) {
        let o = js_sys::Object::new();
        let set = |k: &str, v: f64| {
            let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_f64(v));
        };
        set("workMedianMs", median(&self.work));
        set("ownMedianMs", median(&self.own));
        set("stageMedianMs", median(&self.stage));
        set("plotsMedianMs", median(&self.plots));
        set("intervalMedianMs", median(&self.intervals));
        set("firstFrameMs", self.first_frame_ms.unwrap_or(f64::NAN));
        set("frames", self.frames as f64);
        set("samples", self.work.len() as f64);
        set("workerMs", self.worker_ms.unwrap_or(f64::NAN));
        set("mapCoarseMs", self.map.coarse_ms.unwrap_or(f64::NAN));
        set("mapFullMs", self.map.full_ms.unwrap_or(f64::NAN));
        set("mapCurvesMs", self.map.curves_ms.unwrap_or(f64::NAN));
        set("basinFirstMs", self.basin.first_ms.unwrap_or(f64::NAN));
        set("basinFullMs", self.basin.full_ms.unwrap_or(f64::NAN));
        set("basinCheckedMs", self.basin.checked_ms.unwrap_or(f64::NAN));
        set("returnmapDrawMedianMs", median(&self.returnmap));
        set("returnmapDrawMaxMs", max(&self.returnmap));
        set("workMaxMs", max(&self.work));
        set("workP95PlainMs", quantile(&self.plain, 0.95));
        for (name, ms) in &self.part_max {
            set(&format!("{name}MaxMs"), *ms);
        }
        for (name, times, count) in &self.draws {
            set(&format!("{name}DrawsMedianMs"), median(times));
            set(&format!("{name}Draws"), *count as f64);
        }
        let frames = self.sum_frames.max(1) as f64;
        for (name, total) in &self.part_sum {
            set(&format!("{name}PerFrameMs"), total / frames);
        }
        set("workMeanMs", self.sum_work / frames);
        set("workMaxPlainMs", max(&self.plain));
        set("intervalMaxMs", max(&self.intervals));
        set("mapCells", self.map.cells as f64);
        set("mapBusyMs", self.map.busy_ms);
        set("mapReadyMs", self.map.ready_ms.unwrap_or(f64::NAN));
        set("mapFirstReadyMs", self.map.first_ready_ms.unwrap_or(0.0));
        set("mapHeldMs", self.map.held_ms);
        set("basinHeldMs", self.basin.held_ms);
        let _ = js_sys::Reflect::set(&dom::window(), &JsValue::from_str("bslipPerf"), &o);
    }
}
