//! Gaits: walking (apex in single support) and running (apex in flight),
//! the two kinds of return map (appendix b, d), and the choice of either or
//! both. One definition, with its names, for the CLI, the scan and the page.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A gait: the kind of apex a return map runs between.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Gait {
    /// Apex in single support, map (Δx, y) → (Δx, y).
    Walking,
    /// Apex in flight, map y → y.
    Running,
}

impl Gait {
    /// Both gaits, walking first.
    pub const BOTH: [Gait; 2] = [Gait::Walking, Gait::Running];

    /// `walking` or `running`.
    pub fn as_str(self) -> &'static str {
        match self {
            Gait::Walking => "walking",
            Gait::Running => "running",
        }
    }
}

impl fmt::Display for Gait {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A gait name that is not one of the names allowed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownGait {
    /// The name given.
    pub name: String,
    /// The names allowed, in words.
    pub expected: &'static str,
}

impl fmt::Display for UnknownGait {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown gait {:?}: expected {}",
            self.name, self.expected
        )
    }
}

impl std::error::Error for UnknownGait {}

impl FromStr for Gait {
    type Err = UnknownGait;
    fn from_str(s: &str) -> Result<Gait, UnknownGait> {
        Gait::BOTH
            .into_iter()
            .find(|g| g.as_str() == s)
            .ok_or_else(|| UnknownGait {
                name: s.to_string(),
                expected: "walking or running",
            })
    }
}

/// Which gaits to search: one, or both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GaitChoice {
    /// Walking fixed points only.
    Walking,
    /// Running fixed points only.
    Running,
    /// Both.
    Both,
}

impl GaitChoice {
    /// Every choice.
    pub const ALL: [GaitChoice; 3] = [GaitChoice::Walking, GaitChoice::Running, GaitChoice::Both];

    /// `walking`, `running` or `both`.
    pub fn as_str(self) -> &'static str {
        match self {
            GaitChoice::Walking => "walking",
            GaitChoice::Running => "running",
            GaitChoice::Both => "both",
        }
    }

    /// The gaits chosen, walking first.
    pub fn gaits(self) -> &'static [Gait] {
        match self {
            GaitChoice::Walking => &[Gait::Walking],
            GaitChoice::Running => &[Gait::Running],
            GaitChoice::Both => &Gait::BOTH,
        }
    }

    /// Whether `gait` is chosen.
    pub fn includes(self, gait: Gait) -> bool {
        self.gaits().contains(&gait)
    }
}

impl From<Gait> for GaitChoice {
    fn from(g: Gait) -> GaitChoice {
        match g {
            Gait::Walking => GaitChoice::Walking,
            Gait::Running => GaitChoice::Running,
        }
    }
}

impl fmt::Display for GaitChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for GaitChoice {
    type Err = UnknownGait;
    fn from_str(s: &str) -> Result<GaitChoice, UnknownGait> {
        GaitChoice::ALL
            .into_iter()
            .find(|g| g.as_str() == s)
            .ok_or_else(|| UnknownGait {
                name: s.to_string(),
                expected: "walking, running or both",
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_through_text_and_json() {
        for g in Gait::BOTH {
            assert_eq!(g.as_str().parse::<Gait>(), Ok(g));
            assert_eq!(g.to_string(), g.as_str());
            assert_eq!(
                serde_json::to_string(&g).unwrap(),
                format!("\"{}\"", g.as_str())
            );
            assert!(GaitChoice::from(g).includes(g));
        }
        for c in GaitChoice::ALL {
            assert_eq!(c.as_str().parse::<GaitChoice>(), Ok(c));
            assert_eq!(
                serde_json::to_string(&c).unwrap(),
                format!("\"{}\"", c.as_str())
            );
        }
        assert_eq!(GaitChoice::Both.gaits(), &[Gait::Walking, Gait::Running]);
        assert!(!GaitChoice::Walking.includes(Gait::Running));
        assert!("hopping".parse::<Gait>().is_err());
        assert!("Walking".parse::<GaitChoice>().is_err());
    }
}
