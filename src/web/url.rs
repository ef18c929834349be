//! The page's state in its URL: parsing (clamping out-of-range values with a
//! notice, ignoring garbage) and writing share links. Plain text only: nothing
//! read from the URL is ever inserted as HTML.

use super::config::{self, GaitPref, Preset, StartMode};
use super::text;

/// What the URL asks for. `None` means "not given" (or given as garbage).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UrlState {
    /// α0 (deg).
    pub alpha: Option<f64>,
    /// k (N/m).
    pub k: Option<f64>,
    /// Es (J).
    pub energy: Option<f64>,
    /// A preset, applied before the explicit values.
    pub preset: Option<Preset>,
    /// Start playing at once.
    pub autoplay: Option<bool>,
    /// Playback speed.
    pub speed: Option<f64>,
    /// Panels to show (all when `None`).
    pub panels: Option<Vec<&'static str>>,
    /// Compact view for an iframe.
    pub embed: bool,
    /// High-contrast projector colours.
    pub projector: bool,
    /// Restart mode.
    pub start: Option<StartMode>,
    /// Apex height for the apex start mode (m).
    pub apex_y: Option<f64>,
    /// Gait to show.
    pub gait: Option<GaitPref>,
}

/// A number from the URL: NaN and garbage are ignored with a notice; a
/// literal too large for a float (`1e309`) counts as ±∞, outside every range.
fn number(key: &str, raw: &str, allowed: &str, notices: &mut Vec<String>) -> Option<f64> {
    match raw.trim().parse::<f64>() {
        Ok(v) if !v.is_nan() => Some(v),
        _ => {
            notices.push(format!("ignored {key}: not a number (allowed {allowed})"));
            None
        }
    }
}

/// The allowed range of a parameter as the notices say it.
fn range_text(r: config::Range, scale: f64, unit: &str) -> String {
    format!(
        "{}–{} {unit}",
        text::num(r.min * scale),
        text::num(r.max * scale)
    )
}

/// `v` limited to `r` (scaled), with a notice naming the parameter, the
/// value (compact: never hundreds of digits) and the range.
fn clamped(
    key: &str,
    unit: &str,
    v: f64,
    r: config::Range,
    scale: f64,
    notices: &mut Vec<String>,
) -> f64 {
    let (lo, hi) = (r.min * scale, r.max * scale);
    if v < lo || v > hi {
        let c = v.clamp(lo, hi);
        notices.push(format!(
            "{key} = {} is outside {}: using {}",
            text::num(v),
            range_text(r, scale, unit),
            text::num(c)
        ));
        c
    } else {
        v
    }
}

/// A number of the range `r` (scaled) from the URL, clamped with a notice.
fn ranged(
    key: &str,
    unit: &str,
    raw: &str,
    r: config::Range,
    scale: f64,
    notices: &mut Vec<String>,
) -> Option<f64> {
    let allowed = range_text(r, scale, unit);
    number(key, raw, &allowed, notices).map(|v| clamped(key, unit, v, r, scale, notices))
}

fn flag(key: &str, raw: &str, notices: &mut Vec<String>) -> Option<bool> {
    match raw.trim() {
        "1" | "true" | "yes" | "on" | "" => Some(true),
        "0" | "false" | "no" | "off" => Some(false),
        _ => {
            notices.push(format!("ignored {key}: expected 1 or 0"));
            None
        }
    }
}

/// Parses the query pairs; returns the state and the notices to show.
pub fn parse<I, K, V>(pairs: I) -> (UrlState, Vec<String>)
where
    I: IntoIterator<Item = (K, V)>,
    K: AsRef<str>,
    V: AsRef<str>,
{
    let mut s = UrlState::default();
    let mut notices = Vec::new();
    for (k, v) in pairs {
        let (key, raw) = (k.as_ref(), v.as_ref());
        if raw.len() > 200 {
            notices.push(format!(
                "ignored {}: value too long",
                key.chars().take(20).collect::<String>()
            ));
            continue;
        }
        let n = &mut notices;
        match key {
            "alpha" => s.alpha = ranged(key, "deg", raw, config::ALPHA, 1.0, n),
            "k" => s.k = ranged(key, "N/m", raw, config::K_KN, 1000.0, n),
            "energy" => s.energy = ranged(key, "J", raw, config::ENERGY, 1.0, n),
            "y" => s.apex_y = ranged(key, "m", raw, config::APEX_Y, 1.0, n),
            "speed" => {
                let offered = config::SPEEDS.map(text::num).join(", ");
                s.speed = number(key, raw, &offered, n).map(|v| {
                    let c = v.clamp(config::SPEEDS[0], config::SPEEDS[config::SPEEDS.len() - 1]);
                    // The nearest offered speed.
                    let near = config::SPEEDS
                        .iter()
                        .copied()
                        .min_by(|a, b| (a - c).abs().total_cmp(&(b - c).abs()))
                        .unwrap_or(1.0);
                    if (near - v).abs() > 1e-9 {
                        n.push(format!(
                            "speed = {} is not offered ({offered}): using {}×",
                            text::num(v),
                            text::num(near)
                        ));
                    }
                    near
                })
            }
            "preset" => {
                s.preset = config::preset(raw.trim());
                if s.preset.is_none() {
                    n.push("ignored preset: expected A, B, C or running".to_string());
                }
            }
            "autoplay" => s.autoplay = flag(key, raw, n),
            "embed" => s.embed = flag(key, raw, n).unwrap_or(false),
            "theme" | "colorProfile" => match raw.trim() {
                "projector" => s.projector = true,
                "default" | "light" => s.projector = false,
                _ => n.push(format!("ignored {key}: expected projector or default")),
            },
            "start" => {
                s.start = StartMode::parse(raw.trim());
                if s.start.is_none() {
                    n.push("ignored start: expected fp or apex".to_string());
                }
            }
            "gait" => {
                s.gait = GaitPref::parse(raw.trim());
                if s.gait.is_none() {
                    n.push("ignored gait: expected walking or running".to_string());
                }
            }
            "panels" => {
                let mut list = Vec::new();
                for name in raw.split(',').map(str::trim).filter(|x| !x.is_empty()) {
                    match config::PANELS.iter().find(|p| **p == name) {
                        Some(p) if !list.contains(p) => list.push(*p),
                        Some(_) => {}
                        None => n.push("ignored an unknown panel name".to_string()),
                    }
                }
                s.panels = if list.is_empty() { None } else { Some(list) };
            }
            _ => {} // Unknown keys belong to someone else (e.g. the host page).
        }
    }
    (s, notices)
}

/// The state a share link carries.
#[derive(Clone, Debug, PartialEq)]
pub struct ShareState {
    /// α0 (deg).
    pub alpha: f64,
    /// k (N/m).
    pub k: f64,
    /// Es (J).
    pub energy: f64,
    /// Gait shown.
    pub gait: GaitPref,
    /// Restart mode.
    pub start: StartMode,
    /// Apex height (m).
    pub apex_y: f64,
    /// Playback speed.
    pub speed: f64,
    /// Playing.
    pub autoplay: bool,
    /// Projector theme.
    pub projector: bool,
}

fn num(v: f64) -> String {
    // Short but exact enough for the sliders' steps.
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// The query string (without `?`) for `s`, plus `extra` pairs.
pub fn query(s: &ShareState, extra: &[(&str, &str)]) -> String {
    let mut parts = vec![
        format!("alpha={}", num(s.alpha)),
        format!("k={}", num(s.k)),
        format!("energy={}", num(s.energy)),
        format!("gait={}", s.gait.as_str()),
        format!("start={}", s.start.as_str()),
    ];
    if s.start == StartMode::Apex {
        parts.push(format!("y={}", num(s.apex_y)));
    }
    if (s.speed - 1.0).abs() > 1e-9 {
        parts.push(format!("speed={}", num(s.speed)));
    }
    parts.push(format!("autoplay={}", u8::from(s.autoplay)));
    if s.projector {
        parts.push("theme=projector".to_string());
    }
    for (k, v) in extra {
        parts.push(format!("{k}={v}"));
    }
    parts.join("&")
}
