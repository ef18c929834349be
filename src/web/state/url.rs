//! The page's state in its URL: reading it as [`Choice`]s (clamping
//! out-of-range values with a notice, ignoring garbage) and writing share
//! links from [`Choices`]. Plain text only: nothing read from the URL is
//! ever inserted as HTML.

use super::action::Action;
use super::choices::PANELS;
use super::choices::{BranchAxis, Choice, Choices, Panels, StartMode};
use super::config;
use super::quantity::{self, Quantity, Units};
use super::text;
use super::words;
use bslip::i18n::{Args, Lang};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::param::Param;
use bslip::model::studies::presets;

/// A number from the URL: NaN and garbage are ignored with a notice; a
/// literal too large for a float (`1e309`) counts as ±∞, outside every range.
fn number(key: &str, raw: &str, allowed: &str, notices: &mut Vec<String>) -> Option<f64> {
    match raw.trim().parse::<f64>() {
        Ok(v) if !v.is_nan() => Some(v),
        _ => {
            notices.push(words::ta(
                "notice-not-a-number",
                Args::new().str("key", key).str("allowed", allowed),
            ));
            None
        }
    }
}

/// The choice of the quantity `q` from the URL (SI units), clamped with a notice.
fn quantity(q: &Quantity, raw: &str, notices: &mut Vec<String>) -> Option<Choice> {
    let v = number(q.key, raw, &q.allowed(Units::Si), notices)?;
    let (v, notice) = q.limit(q.key, v, Units::Si);
    notices.extend(notice);
    Some(q.choice(v))
}

/// The offered speed nearest the URL's, with a notice if it is not offered.
fn speed(raw: &str, notices: &mut Vec<String>) -> Option<f64> {
    let offered = config::SPEEDS
        .map(text::num)
        .join(&words::t("list-separator"));
    let v = number("speed", raw, &offered, notices)?;
    let c = v.clamp(config::SPEEDS[0], config::SPEEDS[config::SPEEDS.len() - 1]);
    let near = config::SPEEDS
        .iter()
        .copied()
        .min_by(|a, b| (a - c).abs().total_cmp(&(b - c).abs()))
        .unwrap_or(1.0);
    if (near - v).abs() > 1e-9 {
        notices.push(words::ta(
            "notice-speed-not-offered",
            Args::new()
                .str("value", text::num(v))
                .str("offered", offered)
                .str("using", text::num(near)),
        ));
    }
    Some(near)
}

fn flag(key: &str, raw: &str, notices: &mut Vec<String>) -> Option<bool> {
    match raw.trim() {
        "1" | "true" | "yes" | "on" | "" => Some(true),
        "0" | "false" | "no" | "off" => Some(false),
        _ => {
            notices.push(words::ta(
                "notice-expected-flag",
                Args::new().str("key", key),
            ));
            None
        }
    }
}

/// The return map's N from the URL: a whole number of steps, clamped to
/// 1–[`config::MAX_BASIN_STEPS`] with a notice.
fn basin_steps(raw: &str, notices: &mut Vec<String>) -> Option<u32> {
    let max = config::MAX_BASIN_STEPS;
    let allowed = words::ta("range-whole", Args::new().str("max", max.to_string()));
    let v = number("basin_n", raw, &allowed, notices)?;
    if v.fract() != 0.0 {
        notices.push(words::ta(
            "notice-basin-not-whole",
            Args::new()
                .str("value", text::num(v))
                .str("allowed", allowed),
        ));
        return None;
    }
    let c = v.clamp(1.0, max as f64);
    if c != v {
        notices.push(words::ta(
            "notice-basin-outside",
            Args::new()
                .str("value", text::num(v))
                .str("max", max.to_string())
                .str("using", text::num(c)),
        ));
    }
    Some(c as u32)
}

/// The return map's view from the URL: `dx_from,dx_to,y_from,y_to` (m),
/// finite, each from below its to, y above the ground, none beyond 10 m.
fn section(raw: &str) -> Option<[f64; 4]> {
    let v: Vec<f64> = raw
        .split(',')
        .map(|x| x.trim().parse::<f64>().ok())
        .collect::<Option<_>>()?;
    let v: [f64; 4] = v.try_into().ok()?;
    let ok = v.iter().all(|x| x.is_finite() && x.abs() <= 10.0)
        && v[0] < v[1]
        && v[2] < v[3]
        && v[2] > 0.0;
    ok.then_some(v)
}

/// "A, B, C or running": the presets' names.
fn preset_names() -> String {
    let names: Vec<&str> = presets::PRESETS.iter().map(|p| p.name).collect();
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => words::ta(
            "list-or",
            Args::new()
                .str("first", rest.join(&words::t("list-separator")))
                .str("last", *last),
        ),
        _ => names.join(""),
    }
}

/// The page's language tags, as a notice lists them.
fn lang_tags() -> String {
    Lang::ALL.map(Lang::tag).join(", ")
}

/// The language the page starts in: the last `lang=` of the query `pairs`
/// if it names one the page speaks, else the first of the browser's
/// `preferred` languages (`navigator.languages`) it speaks, else English
/// (`bslip::i18n::negotiate`).
pub fn initial_lang(pairs: &[(String, String)], preferred: &[&str]) -> Lang {
    let last = pairs
        .iter()
        .rev()
        .find(|(k, _)| k == "lang")
        .map(|(_, v)| v.as_str());
    bslip::i18n::negotiate(last, preferred).lang
}

/// Parses the query pairs: the choices they make, to be applied in order
/// (a preset first, then the embed view and the layout, then the rest as given, so that
/// explicit values override the preset), and the notices to show.
pub fn parse<I, K, V>(pairs: I) -> (Vec<Choice>, Vec<String>)
where
    I: IntoIterator<Item = (K, V)>,
    K: AsRef<str>,
    V: AsRef<str>,
{
    let pairs: Vec<(K, V)> = pairs.into_iter().collect();
    let pairs: Vec<(&str, &str)> = pairs
        .iter()
        .map(|(k, v)| (k.as_ref(), v.as_ref()))
        .collect();
    parse_pairs(&pairs)
}

/// [`parse`], once for every kind of pairs (one copy of its code in the
/// page's wasm, not one per caller's type).
#[inline(never)]
fn parse_pairs(pairs: &[(&str, &str)]) -> (Vec<Choice>, Vec<String>) {
    let (mut preset, mut embed, mut layout, mut rest) = (None, None, None, Vec::new());
    let mut notices = Vec::new();
    for &(key, raw) in pairs {
        if raw.len() > 200 {
            notices.push(words::ta(
                "notice-value-too-long",
                Args::new().str("key", key.chars().take(20).collect::<String>()),
            ));
            continue;
        }
        let n = &mut notices;
        if let Some(q) = quantity::QUANTITIES.iter().find(|q| q.key == key) {
            rest.extend(quantity(q, raw, n));
            continue;
        }
        match key {
            "speed" => rest.extend(speed(raw, n).map(Choice::Speed)),
            "preset" => {
                preset = presets::preset(raw.trim()).map(Choice::Preset);
                if preset.is_none() {
                    n.push(words::ta(
                        "notice-ignored-preset",
                        Args::new().str("names", preset_names()),
                    ));
                }
            }
            "autoplay" => rest.extend(flag(key, raw, n).map(Choice::Play)),
            "embed" => embed = Some(Choice::Embed(flag(key, raw, n).unwrap_or(false))),
            "layout" => match raw.trim() {
                "present" => layout = Some(Choice::Present(true)),
                "default" => layout = Some(Choice::Present(false)),
                _ => n.push(words::t("notice-ignored-layout")),
            },
            "theme" | "colorProfile" => match raw.trim() {
                "projector" => rest.push(Choice::Projector(true)),
                "default" | "light" => rest.push(Choice::Projector(false)),
                _ => n.push(words::ta(
                    "notice-ignored-theme",
                    Args::new().str("key", key),
                )),
            },
            "start" => match raw.trim().parse::<StartMode>() {
                Ok(m) => rest.push(Choice::Start(m)),
                Err(_) => n.push(words::t("notice-ignored-start")),
            },
            "gait" => match raw.trim().parse::<Gait>() {
                Ok(g) => rest.push(Choice::Gait(g)),
                Err(_) => n.push(words::t("notice-ignored-gait")),
            },
            "panels" => {
                let mut names = Vec::new();
                for name in raw.split(',').map(str::trim).filter(|x| !x.is_empty()) {
                    if PANELS.contains(&name) {
                        names.push(name);
                    } else {
                        n.push(words::ta(
                            "notice-ignored-panel",
                            Args::new().str("names", PANELS.join(&words::t("list-separator"))),
                        ));
                    }
                }
                let panels = Panels::of(&names);
                if !panels.is_empty() {
                    rest.push(Choice::Panels(panels));
                }
            }
            "ghost" => rest.extend(flag(key, raw, n).map(Choice::Ghost)),
            "vary" => match raw.trim().parse::<Param>() {
                Ok(p) => rest.push(Choice::Vary(p)),
                Err(_) => n.push(words::t("notice-ignored-vary")),
            },
            "branch" => match raw.trim().parse::<BranchAxis>() {
                Ok(a) => rest.push(Choice::BranchAxis(a)),
                Err(_) => n.push(words::t("notice-ignored-branch")),
            },
            "lang" => match Lang::from_tag(raw) {
                Some(l) => rest.push(Choice::Lang(l)),
                None => n.push(words::ta(
                    "notice-ignored-lang",
                    Args::new().str("languages", lang_tags()),
                )),
            },
            "basin_n" => rest.extend(basin_steps(raw, n).map(Choice::BasinSteps)),
            "section" => match section(raw) {
                Some(v) => rest.push(Choice::Section(Some(v))),
                None => n.push(words::t("notice-ignored-section")),
            },
            _ => {} // Unknown keys belong to someone else (e.g. the host page).
        }
    }
    let mut changes: Vec<Choice> = preset.into_iter().chain(embed).chain(layout).collect();
    changes.extend(rest);
    (changes, notices)
}

/// The actions of the query `pairs`: its choices in order ([`parse`]),
/// then a notice for each problem.
pub fn actions<I, K, V>(pairs: I) -> Vec<Action>
where
    I: IntoIterator<Item = (K, V)>,
    K: AsRef<str>,
    V: AsRef<str>,
{
    let (changes, notices) = parse(pairs);
    changes
        .into_iter()
        .map(Action::Choose)
        .chain(notices.into_iter().map(Action::Notice))
        .collect()
}

fn short(v: f64) -> String {
    // Short but exact enough for the sliders' steps.
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// The query string (without `?`) of a share link to `c`, plus `extra` pairs.
pub fn query(c: &Choices, extra: &[(&str, &str)]) -> String {
    let mut parts: Vec<String> = [quantity::ALPHA, quantity::STIFFNESS, quantity::ENERGY]
        .iter()
        .map(|q| format!("{}={}", q.key, short(q.get(c))))
        .collect();
    parts.push(format!("gait={}", c.gait.as_str()));
    parts.push(format!("start={}", c.start.as_str()));
    if c.start == StartMode::Apex {
        parts.push(format!("{}={}", quantity::APEX_Y.key, short(c.apex_y)));
    }
    if (c.speed - 1.0).abs() > 1e-9 {
        parts.push(format!("speed={}", short(c.speed)));
    }
    parts.push(format!("autoplay={}", u8::from(c.play)));
    if c.projector {
        parts.push("theme=projector".to_string());
    }
    if c.ghost {
        parts.push("ghost=1".to_string());
    }
    if c.present {
        parts.push("layout=present".to_string());
    }
    // The panels chosen, unless the layout's own.
    let layouts = c.present.then(Panels::present);
    if let Some(p) = c.panels.filter(|p| Some(*p) != layouts) {
        parts.push(format!("panels={}", p.names().join(",")));
    }
    if c.basin_steps != Choices::default().basin_steps {
        parts.push(format!("basin_n={}", c.basin_steps));
    }
    let default = Choices::default();
    if c.vary != default.vary {
        parts.push(format!("vary={}", c.vary.as_str()));
    }
    if c.branch_axis != default.branch_axis {
        parts.push(format!("branch={}", c.branch_axis.as_str()));
    }
    if let Some(v) = c.section {
        let v: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
        parts.push(format!("section={}", v.join(",")));
    }
    if c.lang != Lang::En {
        parts.push(format!("lang={}", c.lang.tag()));
    }
    for (k, v) in extra {
        parts.push(format!("{k}={v}"));
    }
    parts.join("&")
}
