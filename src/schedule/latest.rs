//! [`Latest`]: requests of which only the latest counts.
//!
//! A dragged slider asks for a new fixed-point search at every step and a
//! new Es starts a new scan: what was asked before is of no interest once
//! something newer is. Each request gets the next id ([`Latest::issue`]);
//! a reply counts only if it answers the latest ([`Latest::settle`]); of
//! the requests that could not be sent yet, only the latest waits
//! ([`Latest::hold`]). The page's analysis requests, the fixed-point
//! worker's queue and the generations of the map's and the basin's
//! schedulers are all this one rule.

/// The latest of a sequence of requests, and the one waiting to be sent;
/// see the module documentation.
#[derive(Clone, Debug)]
pub struct Latest<T> {
    next: u32,
    latest: Option<u32>,
    waiting: Option<T>,
}

impl<T> Default for Latest<T> {
    fn default() -> Self {
        Latest::new()
    }
}

impl<T> Latest<T> {
    /// Nothing asked yet; the first id is 1.
    pub fn new() -> Latest<T> {
        Latest {
            next: 1,
            latest: None,
            waiting: None,
        }
    }

    /// A new request's id (never 0, wrapping after u32::MAX): from now on
    /// only it counts.
    pub fn issue(&mut self) -> u32 {
        let id = self.next;
        self.next = self.next.wrapping_add(1).max(1);
        self.latest = Some(id);
        id
    }

    /// The latest request's id, if one is awaited.
    pub fn latest(&self) -> Option<u32> {
        self.latest
    }

    /// Whether `id` is the latest request (still awaited).
    pub fn is_latest(&self, id: u32) -> bool {
        self.latest == Some(id)
    }

    /// A reply to `id` came: true if it is the latest, which is then no
    /// longer awaited; false (a stale reply) otherwise.
    pub fn settle(&mut self, id: u32) -> bool {
        let is = self.is_latest(id);
        if is {
            self.latest = None;
        }
        is
    }

    /// Awaits nothing: every reply is stale from now on.
    pub fn forget(&mut self) {
        self.latest = None;
    }

    /// `item` waits to be sent, in place of any that waited before.
    pub fn hold(&mut self, item: T) {
        self.waiting = Some(item);
    }

    /// The request waiting to be sent, if any (it no longer waits).
    pub fn take_waiting(&mut self) -> Option<T> {
        self.waiting.take()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_reply_to_the_latest_request_counts_once() {
        let mut l: Latest<()> = Latest::new();
        assert_eq!(l.latest(), None);
        let a = l.issue();
        let b = l.issue();
        assert_ne!(a, b);
        assert!(!l.settle(a), "an older request's reply is stale");
        assert!(l.is_latest(b));
        assert!(l.settle(b));
        assert!(!l.settle(b), "settled once");
        let c = l.issue();
        l.forget();
        assert!(!l.settle(c), "forgotten");
    }

    #[test]
    fn ids_are_never_zero_and_wrap() {
        let mut l: Latest<()> = Latest {
            next: u32::MAX,
            latest: None,
            waiting: None,
        };
        assert_eq!(l.issue(), u32::MAX);
        assert_eq!(l.issue(), 1);
    }

    #[test]
    fn of_the_waiting_only_the_latest_is_sent() {
        let mut l = Latest::new();
        l.hold("α0 = 69");
        l.hold("α0 = 70");
        l.hold("α0 = 71");
        assert_eq!(l.take_waiting(), Some("α0 = 71"));
        assert_eq!(l.take_waiting(), None);
    }
}
