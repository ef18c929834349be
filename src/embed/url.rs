//! The page's URL as an embedding host writes it (docs/guide.md, "URL
//! parameters"; docs/embedding.md): which value of a repeated key counts,
//! and the `origin=` allowed to drive the page, compared as browsers
//! compare origins. Pure, for the page (`web::state::url`, `web::embed`) and the
//! native tests; `www/bslip-lesson.js` follows the same rule for its keys.

/// The pairs with each key once, with its **last** value, at the place of
/// its last occurrence (`alpha=60&k=9000&alpha=70` → `k=9000&alpha=70`).
/// An ignored last value (garbage) leaves the key unset: earlier values of
/// it do not count either.
pub fn last_wins<K: AsRef<str>, V>(pairs: Vec<(K, V)>) -> Vec<(K, V)> {
    let keys: Vec<String> = pairs.iter().map(|(k, _)| k.as_ref().to_string()).collect();
    pairs
        .into_iter()
        .enumerate()
        .filter(|(i, _)| !keys[i + 1..].contains(&keys[*i]))
        .map(|(_, p)| p)
        .collect()
}

/// The origin `raw` names, in the form browsers give an event's origin:
/// scheme and host in lower case (they compare without regard to case), no
/// default port (`:80` for http, `:443` for https), no trailing `/`.
/// Anything after the host (a path) is kept, so that such a value matches
/// no origin, as before. `None` for an empty value or `*` (any origin).
pub fn origin(raw: &str) -> Option<String> {
    let v = raw.trim().trim_end_matches('/');
    if v.is_empty() || v == "*" {
        return None;
    }
    let Some((scheme, rest)) = v.split_once("://") else {
        return Some(v.to_ascii_lowercase());
    };
    let scheme = scheme.to_ascii_lowercase();
    let end = rest.find(['/', '?', '#']).unwrap_or(rest.len());
    let (host, tail) = rest.split_at(end);
    let mut host = host.to_ascii_lowercase();
    let default_port = match scheme.as_str() {
        "http" | "ws" => Some(":80"),
        "https" | "wss" => Some(":443"),
        _ => None,
    };
    if let Some(port) = default_port {
        if let Some(h) = host.strip_suffix(port) {
            host = h.to_string();
        }
    }
    Some(format!("{scheme}://{host}{tail}"))
}

/// Whether the origins `a` and `b` are the same ([`origin`] of each).
pub fn same_origin(a: &str, b: &str) -> bool {
    origin(a).is_some_and(|a| origin(b) == Some(a))
}
