//! When a panel is drawn: its redraw [`Key`], what it would show now, as
//! two fingerprints ([`Print`]) of the values drawn — the part that is
//! drawn at once when it changes (`now`), and the part that may wait
//! `wait_ms` (`soon`: e.g. new cells of a filling map) — and [`Drawn`], the
//! key it was last drawn with. Two drawings with the same key look the
//! same, so a frame that would draw what the canvas shows draws nothing.

/// A fingerprint of values (64-bit FNV-1a of their bits): equal values
/// give equal prints; different ones differ but for a 2⁻⁶⁴ chance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Print(u64);

impl Default for Print {
    fn default() -> Self {
        Print(0xcbf2_9ce4_8422_2325)
    }
}

impl Print {
    /// Adds the bytes `b`.
    fn bytes(mut self, b: &[u8]) -> Print {
        for &x in b {
            self.0 ^= x as u64;
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
        self
    }

    /// Adds a number (by its bits: −0 and 0 differ, as drawn text may).
    pub fn f(self, v: f64) -> Print {
        self.bytes(&v.to_bits().to_le_bytes())
    }

    /// Adds several numbers.
    pub fn fs(self, vs: &[f64]) -> Print {
        vs.iter().fold(self, |p, &v| p.f(v))
    }

    /// Adds a count or an index.
    pub fn u(self, v: u64) -> Print {
        self.bytes(&v.to_le_bytes())
    }

    /// Adds a flag.
    pub fn b(self, v: bool) -> Print {
        self.bytes(&[v as u8])
    }

    /// Adds a number that may be missing (missing differs from any number).
    pub fn opt(self, v: Option<f64>) -> Print {
        match v {
            Some(v) => self.b(true).f(v),
            None => self.b(false),
        }
    }

    /// Adds text.
    pub fn s(self, v: &str) -> Print {
        self.u(v.len() as u64).bytes(v.as_bytes())
    }
}

/// A panel's redraw key; see the module documentation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key {
    /// Drawn at once when it changes.
    pub now: Print,
    /// Drawn at most every `wait_ms` when only it changes.
    pub soon: Print,
    /// The least time between drawings for a change of `soon` alone (ms).
    pub wait_ms: f64,
}

impl Key {
    /// A key whose every change is drawn at once.
    pub fn at_once(now: Print) -> Key {
        Key {
            now,
            soon: Print::default(),
            wait_ms: 0.0,
        }
    }

    /// A key whose `soon` part may wait `wait_ms`.
    pub fn with_soon(now: Print, soon: Print, wait_ms: f64) -> Key {
        Key { now, soon, wait_ms }
    }

    /// The key with a canvas's look in its `now` part: its size in
    /// device pixels `w` × `h`, the device pixel ratio, and the theme (its
    /// background and scale); a new size or theme is drawn at once.
    pub fn with_look(self, (w, h): (u32, u32), dpr: f64, theme: (&str, f64)) -> Key {
        Key {
            now: self
                .now
                .u(w as u64)
                .u(h as u64)
                .f(dpr)
                .s(theme.0)
                .f(theme.1)
                // The words on screen (a language switch redraws every panel).
                .u(super::words::generation() as u64),
            ..self
        }
    }
}

/// A panel's last drawing: the key and when (ms).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Drawn {
    key: Option<Key>,
    at: f64,
}

impl Drawn {
    /// Whether `key` at `now` (ms) asks for a drawing: never drawn, a new
    /// `now` part, or a new `soon` part `wait_ms` after the last drawing.
    pub fn due(&self, key: &Key, now: f64) -> bool {
        match &self.key {
            None => true,
            Some(k) => k.now != key.now || (k.soon != key.soon && now - self.at >= key.wait_ms),
        }
    }

    /// It was drawn with `key` at `now`.
    pub fn drew(&mut self, key: Key, now: f64) {
        *self = Drawn {
            key: Some(key),
            at: now,
        };
    }

    /// Draw it again next time, whatever the key.
    pub fn forget(&mut self) {
        self.key = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_values_print_alike_and_any_change_shows() {
        let p = Print::default().f(0.5).u(3).b(true).s("A").opt(None);
        assert_eq!(p, Print::default().f(0.5).u(3).b(true).s("A").opt(None));
        for q in [
            Print::default().f(0.5000001).u(3).b(true).s("A").opt(None),
            Print::default().f(0.5).u(4).b(true).s("A").opt(None),
            Print::default().f(0.5).u(3).b(false).s("A").opt(None),
            Print::default().f(0.5).u(3).b(true).s("B").opt(None),
            Print::default().f(0.5).u(3).b(true).s("A").opt(Some(0.0)),
            Print::default().f(-0.0).u(3).b(true).s("A").opt(None),
        ] {
            assert_ne!(p, q);
        }
        // Text and its neighbours do not run together.
        assert_ne!(
            Print::default().s("ab").s("c"),
            Print::default().s("a").s("bc")
        );
    }

    #[test]
    fn a_change_now_draws_at_once_a_change_soon_waits() {
        let k = |now: u64, soon: u64| {
            Key::with_soon(Print::default().u(now), Print::default().u(soon), 100.0)
        };
        let mut d = Drawn::default();
        assert!(d.due(&k(0, 0), 0.0), "never drawn");
        d.drew(k(0, 0), 0.0);
        assert!(!d.due(&k(0, 0), 5000.0), "the same: never again");
        assert!(d.due(&k(1, 0), 1.0), "now: at once");
        assert!(!d.due(&k(0, 1), 99.0), "soon: waits");
        assert!(d.due(&k(0, 1), 100.0));
        d.forget();
        assert!(d.due(&k(0, 0), 0.0));
        let look = |w| Key::at_once(Print::default()).with_look((w, 100), 1.0, ("#fff", 1.0));
        d.drew(look(300), 0.0);
        assert!(d.due(&look(301), 0.0), "a new size draws at once");
    }
}
