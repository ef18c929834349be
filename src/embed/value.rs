//! A JSON value and its reader, for the host's messages ([`super::message`]):
//! null, a boolean, a number, a string, an array, or an object whose keys
//! keep the order they were written in. Its methods are named as
//! `serde_json::Value`'s (`get`, `as_f64`, `as_str`, `as_object`, …), so
//! code reads the same; it is the page's own because serde_json's reader
//! and value cost the page's wasm about 20 kB (docs/performance.md).
//!
//! [`read`] is JSON as RFC 8259 defines it (what `JSON.stringify` writes):
//! anything else, a number too large for an `f64` (`1e400`), a lone
//! surrogate (`"\ud800"`), or text after the value, is `None`.

use std::fmt;

/// A JSON number: an `f64` (JSON.stringify writes nothing else).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Number(f64);

impl Number {
    /// The number.
    pub fn as_f64(&self) -> Option<f64> {
        Some(self.0)
    }

    /// The number if it is a whole number from 0 to 2^53.
    pub fn as_u64(&self) -> Option<u64> {
        let v = self.0;
        (v >= 0.0 && v.fract() == 0.0 && v <= 9_007_199_254_740_992.0).then_some(v as u64)
    }
}

impl From<f64> for Number {
    fn from(v: f64) -> Number {
        Number(v)
    }
}

impl fmt::Display for Number {
    /// Compactly ([`compact`]): `14000`, `69.5`, `1e+308`.
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(&compact(self.0))
    }
}

/// A number written compactly: the shortest digits that read back, without
/// an exponent from 1e-6 to 1e15 (`14000`, `0.97`), else with one as
/// JavaScript writes it (`1e+308`, `1e-7`), never hundreds of digits.
pub fn compact(v: f64) -> String {
    if !v.is_finite() || v == 0.0 || (1e-6..1e15).contains(&v.abs()) {
        return format!("{v}");
    }
    let s = format!("{v:e}");
    match s.split_once('e') {
        Some((m, e)) if !e.starts_with('-') => format!("{m}e+{e}"),
        _ => s,
    }
}

/// An object's members in the order written; a key written twice keeps its
/// first place and its last value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Map<K = String, V = Value>(Vec<(K, V)>);

impl Map {
    /// An empty object.
    pub fn new() -> Map {
        Map(Vec::new())
    }

    /// The value of `key`.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.0.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }

    /// Whether `key` is a member.
    pub fn contains_key(&self, key: &str) -> bool {
        self.get(key).is_some()
    }

    /// Sets `key` to `v` (in its old place, if it was a member).
    pub fn insert(&mut self, key: String, v: Value) {
        match self.0.iter_mut().find(|(k, _)| *k == key) {
            Some((_, old)) => *old = v,
            None => self.0.push((key, v)),
        }
    }

    /// The members in order.
    pub fn iter(&self) -> impl Iterator<Item = (&String, &Value)> {
        self.0.iter().map(|(k, v)| (k, v))
    }

    /// The number of members.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

impl<'a> IntoIterator for &'a Map {
    type Item = (&'a String, &'a Value);
    type IntoIter = std::iter::Map<std::slice::Iter<'a, (String, Value)>, MemberRef>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter().map(member_ref)
    }
}

/// `&(K, V)` as `(&K, &V)`.
type MemberRef = for<'b> fn(&'b (String, Value)) -> (&'b String, &'b Value);

fn member_ref(m: &(String, Value)) -> (&String, &Value) {
    (&m.0, &m.1)
}

/// A JSON value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number.
    Number(Number),
    /// A string.
    String(String),
    /// An array.
    Array(Vec<Value>),
    /// An object.
    Object(Map),
}

impl Value {
    /// The member `key` of an object.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.as_object()?.get(key)
    }

    /// The number, if this is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Number(n) => n.as_f64(),
            _ => None,
        }
    }

    /// The whole number from 0 to 2^53, if this is one.
    pub fn as_u64(&self) -> Option<u64> {
        match self {
            Value::Number(n) => n.as_u64(),
            _ => None,
        }
    }

    /// The string, if this is one.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(s) => Some(s),
            _ => None,
        }
    }

    /// The boolean, if this is one.
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Value::Bool(b) => Some(*b),
            _ => None,
        }
    }

    /// The members, if this is an object.
    pub fn as_object(&self) -> Option<&Map> {
        match self {
            Value::Object(m) => Some(m),
            _ => None,
        }
    }

    /// The items, if this is an array.
    pub fn as_array(&self) -> Option<&Vec<Value>> {
        match self {
            Value::Array(a) => Some(a),
            _ => None,
        }
    }

    /// Whether this is `null`.
    pub fn is_null(&self) -> bool {
        *self == Value::Null
    }

    /// Whether this is an object.
    pub fn is_object(&self) -> bool {
        self.as_object().is_some()
    }

    /// Whether this is an array.
    pub fn is_array(&self) -> bool {
        self.as_array().is_some()
    }
}

impl From<&str> for Value {
    fn from(s: &str) -> Value {
        Value::String(s.into())
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Value {
        Value::Number(Number(v))
    }
}

/// Reads the JSON `text` as a whole.
pub fn read(text: &str) -> Option<Value> {
    read_nested(text, usize::MAX)
}

/// Reads the JSON `text`, but reads objects and arrays only `levels` deep:
/// one deeper is checked and skipped (without recursion, so at any depth)
/// and stands as `null`. `read_nested(t, 1)` reads a message's own fields
/// and skips their contents.
pub fn read_nested(text: &str, levels: usize) -> Option<Value> {
    let mut r = Reader {
        s: text.as_bytes(),
        at: 0,
    };
    let v = r.value(levels)?;
    r.space();
    (r.at == r.s.len()).then_some(v)
}

struct Reader<'a> {
    s: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.at).copied()
    }

    fn space(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.at += 1;
        }
    }

    /// Skips white space, then `b` if it is next.
    fn eat(&mut self, b: u8) -> bool {
        self.space();
        let yes = self.peek() == Some(b);
        self.at += usize::from(yes);
        yes
    }

    fn word(&mut self, w: &str) -> Option<()> {
        let end = self.at + w.len();
        (self.s.get(self.at..end)? == w.as_bytes()).then(|| self.at = end)
    }

    /// A value; objects and arrays read `levels` deep.
    fn value(&mut self, levels: usize) -> Option<Value> {
        self.space();
        let b = self.peek()?;
        if matches!(b, b'{' | b'[') && levels == 0 {
            self.skip()?;
            return Some(Value::Null);
        }
        Some(match b {
            b'{' => {
                self.at += 1;
                let mut m = Map::new();
                if !self.eat(b'}') {
                    loop {
                        let k = self.key()?;
                        m.insert(k, self.value(levels - 1)?);
                        if self.eat(b'}') {
                            break;
                        }
                        self.eat(b',').then_some(())?;
                    }
                }
                Value::Object(m)
            }
            b'[' => {
                self.at += 1;
                let mut a = Vec::new();
                if !self.eat(b']') {
                    loop {
                        a.push(self.value(levels - 1)?);
                        if self.eat(b']') {
                            break;
                        }
                        self.eat(b',').then_some(())?;
                    }
                }
                Value::Array(a)
            }
            _ => self.scalar()?,
        })
    }

    /// An object's key and its colon.
    fn key(&mut self) -> Option<String> {
        self.space();
        let k = self.string()?;
        self.eat(b':').then_some(k)
    }

    /// A string, number, boolean or null.
    fn scalar(&mut self) -> Option<Value> {
        Some(match self.peek()? {
            b'"' => Value::String(self.string()?),
            b't' => self.word("true").map(|_| Value::Bool(true))?,
            b'f' => self.word("false").map(|_| Value::Bool(false))?,
            b'n' => self.word("null").map(|_| Value::Null)?,
            _ => Value::Number(Number(self.number()?)),
        })
    }

    /// A value of any depth, checked and dropped: a stack of the closing
    /// brackets expected instead of recursion.
    fn skip(&mut self) -> Option<()> {
        let mut open = Vec::new();
        loop {
            // A value is next.
            self.space();
            match self.peek()? {
                b'{' => {
                    self.at += 1;
                    if !self.eat(b'}') {
                        open.push(b'}');
                        self.key()?;
                        continue;
                    }
                }
                b'[' => {
                    self.at += 1;
                    if !self.eat(b']') {
                        open.push(b']');
                        continue;
                    }
                }
                _ => {
                    self.scalar()?;
                }
            }
            // After a value: the end of its containers, or the next member.
            loop {
                let Some(&close) = open.last() else {
                    return Some(());
                };
                if self.eat(close) {
                    open.pop();
                } else if self.eat(b',') {
                    if close == b'}' {
                        self.key()?;
                    }
                    break;
                } else {
                    return None;
                }
            }
        }
    }

    /// A number as JSON writes it; none too large for an `f64`.
    fn number(&mut self) -> Option<f64> {
        let start = self.at;
        let digits = |r: &mut Self| {
            let from = r.at;
            while r.peek().is_some_and(|b| b.is_ascii_digit()) {
                r.at += 1;
            }
            r.at > from
        };
        self.at += usize::from(self.peek() == Some(b'-'));
        if self.peek() == Some(b'0') {
            self.at += 1;
        } else {
            digits(self).then_some(())?;
        }
        if self.peek() == Some(b'.') {
            self.at += 1;
            digits(self).then_some(())?;
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            self.at += 1;
            self.at += usize::from(matches!(self.peek(), Some(b'+' | b'-')));
            digits(self).then_some(())?;
        }
        let text = std::str::from_utf8(&self.s[start..self.at]).ok()?;
        text.parse::<f64>().ok().filter(|v| v.is_finite())
    }

    /// Four hex digits of a `\u` escape.
    fn hex4(&mut self) -> Option<u32> {
        let h = std::str::from_utf8(self.s.get(self.at..self.at + 4)?).ok()?;
        self.at += 4;
        u32::from_str_radix(h, 16)
            .ok()
            .filter(|_| !h.starts_with('+'))
    }

    /// A string with its escapes; no control characters unescaped.
    fn string(&mut self) -> Option<String> {
        (self.peek()? == b'"').then_some(())?;
        self.at += 1;
        let mut out = Vec::new();
        loop {
            let b = self.peek()?;
            self.at += 1;
            match b {
                b'"' => return String::from_utf8(out).ok(),
                b'\\' => {
                    let e = self.peek()?;
                    self.at += 1;
                    let c = match e {
                        b'"' | b'\\' | b'/' => char::from(e),
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => {
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                self.word("\\u")?;
                                let lo = self.hex4().filter(|l| (0xDC00..0xE000).contains(l))?;
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            char::from_u32(code)?
                        }
                        _ => return None,
                    };
                    out.extend_from_slice(c.encode_utf8(&mut [0; 4]).as_bytes());
                }
                0..=0x1F => return None,
                _ => out.push(b),
            }
        }
    }
}
