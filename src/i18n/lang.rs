//! The page's languages and how one is chosen: `lang=` in the URL, else
//! the browser's preferred languages (`navigator.languages`, in order),
//! else English. A pure function of those strings ([`negotiate`]).

/// A language the page speaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Lang {
    /// English, built into the page.
    En,
    /// German.
    De,
    /// Spanish.
    Es,
    /// French.
    Fr,
    /// Brazilian Portuguese.
    PtBr,
    /// Chinese in simplified characters.
    ZhHans,
}

impl Lang {
    /// Every language, English first (the order of a language menu).
    pub const ALL: [Lang; 6] = [
        Lang::En,
        Lang::De,
        Lang::Es,
        Lang::Fr,
        Lang::PtBr,
        Lang::ZhHans,
    ];

    /// Its BCP 47 tag: `lang=`, `<html lang>`, the file `www/locales/{tag}.ftl`
    /// and the locale given to `Intl`.
    pub fn tag(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::De => "de",
            Lang::Es => "es",
            Lang::Fr => "fr",
            Lang::PtBr => "pt-BR",
            Lang::ZhHans => "zh-Hans",
        }
    }

    /// The language's name in itself (a language menu's entry).
    pub fn native_name(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::De => "Deutsch",
            Lang::Es => "Español",
            Lang::Fr => "Français",
            Lang::PtBr => "Português (Brasil)",
            Lang::ZhHans => "中文（简体）",
        }
    }

    /// The language's short name in itself (the menu's closed face, which
    /// must fit its width in every engine: "Português", "中文").
    pub fn short_name(self) -> &'static str {
        match self {
            Lang::PtBr => "Português",
            Lang::ZhHans => "中文",
            other => other.native_name(),
        }
    }

    /// The page's language for one BCP 47 tag, case-insensitive, `_` taken
    /// as `-`: `de`, `de-AT` → German; `pt`, `pt-PT`, `pt-BR` → pt-BR;
    /// `zh`, `zh-CN`, `zh-SG`, `zh-Hans-…` → zh-Hans, but not Chinese in
    /// traditional characters (`zh-Hant`, `zh-TW`, `zh-HK`, `zh-MO`), for
    /// which the next preference is taken. Not a well-formed tag: None.
    pub fn from_tag(tag: &str) -> Option<Lang> {
        let tag = tag.trim();
        if tag.is_empty() || tag.len() > 35 {
            return None;
        }
        let parts: Vec<String> = tag
            .split(['-', '_'])
            .map(|p| p.to_ascii_lowercase())
            .collect();
        let well_formed = parts.iter().enumerate().all(|(i, p)| {
            (1..=8).contains(&p.len())
                && if i == 0 {
                    p.bytes().all(|b| b.is_ascii_lowercase())
                } else {
                    p.bytes().all(|b| b.is_ascii_alphanumeric())
                }
        });
        if !well_formed {
            return None;
        }
        let rest = &parts[1..];
        match parts[0].as_str() {
            "en" => Some(Lang::En),
            "de" => Some(Lang::De),
            "es" => Some(Lang::Es),
            "fr" => Some(Lang::Fr),
            "pt" => Some(Lang::PtBr),
            "zh" => {
                let traditional = rest
                    .iter()
                    .any(|p| matches!(p.as_str(), "hant" | "tw" | "hk" | "mo"));
                (!traditional).then_some(Lang::ZhHans)
            }
            _ => None,
        }
    }
}

/// Where the chosen language came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// `lang=` in the URL (or `bslip:set {lang}`, `<bslip-lab lang>`).
    Url,
    /// The browser's preferred languages.
    Browser,
    /// Neither named one the page speaks: English.
    Default,
}

/// The outcome of [`negotiate`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Choice {
    /// The page's language.
    pub lang: Lang,
    /// Why this one.
    pub source: Source,
    /// `lang=` named a language the page does not speak (the value, at most
    /// 40 characters): the page says so in a notice (`notice-ignored-lang`).
    pub ignored: Option<String>,
}

/// The page's language: `url` (the last `lang=` value, if any), else the
/// first of `preferred` (`navigator.languages`) that [`Lang::from_tag`]
/// knows, else English. An empty `lang=` counts as none.
pub fn negotiate(url: Option<&str>, preferred: &[&str]) -> Choice {
    let mut ignored = None;
    if let Some(u) = url.map(str::trim).filter(|u| !u.is_empty()) {
        match Lang::from_tag(u) {
            Some(lang) => {
                return Choice {
                    lang,
                    source: Source::Url,
                    ignored: None,
                }
            }
            None => ignored = Some(u.chars().take(40).collect()),
        }
    }
    match preferred.iter().find_map(|t| Lang::from_tag(t)) {
        Some(lang) => Choice {
            lang,
            source: Source::Browser,
            ignored,
        },
        None => Choice {
            lang: Lang::En,
            source: Source::Default,
            ignored,
        },
    }
}
