//! Stability in words: what a fixed point's eigenvalues say about a
//! disturbance of the apex state, step by step (appendix b: stable when
//! every |λ| < 1). The page and the CLI show these beside the numbers; they
//! are computed from the same eigenvalues, here, once.

use crate::model::maps::fixed_points::FixedPoint;
use crate::model::maps::linalg::Complex;
use serde::{Deserialize, Serialize};

/// What the leading eigenvalue (largest |λ|) does to a small disturbance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityWords {
    /// The factor by which a disturbance grows or shrinks per step: |λ|max.
    pub factor: f64,
    /// Steps for a disturbance to shrink to half, ln 2 / −ln |λ| (stable only).
    pub halving_steps: Option<f64>,
    /// Steps for a disturbance to double, ln 2 / ln |λ| (unstable only).
    pub doubling_steps: Option<f64>,
    /// The turn per step (deg, 0–180) of a complex pair: arg λ.
    pub turn_deg: Option<f64>,
    /// A negative real leading eigenvalue: the disturbance changes sign
    /// every step.
    pub flips: bool,
    /// The above as one sentence.
    pub sentence: String,
}

/// Below this distance from 1, |λ| counts as neutral in the words (the
/// eigenvalues themselves are exact to about 1e-9).
const NEUTRAL: f64 = 1e-9;

/// The words for the leading eigenvalue of `fp`.
pub fn describe(fp: &FixedPoint) -> StabilityWords {
    let lead = fp
        .eigenvalues
        .iter()
        .copied()
        .fold(None::<Complex>, |best, l| match best {
            Some(b) if b.abs() >= l.abs() => Some(b),
            _ => Some(l),
        })
        .unwrap_or(Complex { re: 0.0, im: 0.0 });
    describe_eigenvalue(lead)
}

/// The words for one eigenvalue `l` taken as the leading one.
pub fn describe_eigenvalue(l: Complex) -> StabilityWords {
    let factor = l.abs();
    let turn_deg = (l.im != 0.0).then(|| l.im.atan2(l.re).abs().to_degrees());
    let flips = l.im == 0.0 && l.re < 0.0;
    let ln = factor.ln();
    let (halving_steps, doubling_steps) = if (factor - 1.0).abs() <= NEUTRAL {
        (None, None)
    } else if factor < 1.0 {
        (Some(std::f64::consts::LN_2 / -ln), None)
    } else {
        (None, Some(std::f64::consts::LN_2 / ln))
    };
    let motion = match (turn_deg, flips) {
        (Some(t), _) => format!(" and turns {t:.0}° per step"),
        (None, true) => " and changes side every step".to_string(),
        (None, false) => String::new(),
    };
    let sentence = if let Some(h) = halving_steps {
        if factor == 0.0 {
            format!("a disturbance vanishes in one step{motion}")
        } else {
            format!("a disturbance shrinks to half in {h:.1} steps{motion}")
        }
    } else if doubling_steps.is_some() {
        format!("unstable: a 1 mm error grows ×{factor:.2} per step{motion}")
    } else {
        format!("neutral: a disturbance neither grows nor shrinks{motion}")
    };
    StabilityWords {
        factor,
        halving_steps,
        doubling_steps,
        turn_deg,
        flips,
        sentence,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex {
        Complex { re, im }
    }

    #[test]
    fn the_words_follow_from_the_eigenvalue() {
        // A: 0.804 ± 0.557i, |λ| 0.978: half in ln 2/−ln 0.978 = 31.2 steps, 35° a step.
        let a = describe_eigenvalue(c(0.803986, 0.556859));
        assert!((a.factor - 0.978).abs() < 1e-3);
        let h = a.halving_steps.unwrap();
        assert!((0.978f64.powf(h) - 0.5).abs() < 1e-3, "{h}");
        assert!((a.turn_deg.unwrap() - 34.7).abs() < 0.1);
        assert_eq!(
            a.sentence,
            "a disturbance shrinks to half in 31.2 steps and turns 35° per step"
        );
        let u = describe_eigenvalue(c(1.21, 0.0));
        assert_eq!(u.sentence, "unstable: a 1 mm error grows ×1.21 per step");
        assert!((1.21f64.powf(u.doubling_steps.unwrap()) - 2.0).abs() < 1e-12);
        let f = describe_eigenvalue(c(-0.5, 0.0));
        assert!(f.flips && f.turn_deg.is_none());
        assert_eq!(
            f.sentence,
            "a disturbance shrinks to half in 1.0 steps and changes side every step"
        );
        let n = describe_eigenvalue(c(1.0, 0.0));
        assert!(n.halving_steps.is_none() && n.doubling_steps.is_none());
        assert!(n.sentence.starts_with("neutral"));
    }
}
