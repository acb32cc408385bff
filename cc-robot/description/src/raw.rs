//! The front ends' common input: items of `key = value` entries, values as written, each
//! with a location of the front end's choosing (a span, a byte range, or `()`).

/// A value as written.
///
/// ```
/// let v = cc_description::RawValue::Text("pi / 2".to_owned(), ());
/// assert_eq!(*v.location(), ());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum RawValue<L> {
    /// A number literal of the front end (a TOML integer or float).
    Number(f64, L),
    /// Text: a word (`through`, `uv`, a name) or an expression (`2 * pi / 3`, `30 deg`);
    /// the key decides which.
    Text(String, L),
    /// `[a, b, ...]`.
    List(Vec<RawValue<L>>, L),
    /// `{ key = value, ... }` (only the old tendon spelling used one).
    Table(Vec<RawEntry<L>>, L),
    /// Anything else (a boolean, a date), named for the message.
    Other(&'static str, L),
}

impl<L> RawValue<L> {
    /// Where the value was written.
    ///
    /// ```
    /// assert_eq!(*cc_description::RawValue::Number(1.0, 7).location(), 7);
    /// ```
    pub fn location(&self) -> &L {
        match self {
            Self::Number(_, l) | Self::Text(_, l) | Self::List(_, l) | Self::Table(_, l) | Self::Other(_, l) => l,
        }
    }
}

/// `key = value`.
///
/// ```
/// let e = cc_description::RawEntry::new("length", cc_description::RawValue::Number(480.0, ()));
/// assert_eq!(e.key, "length");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RawEntry<L> {
    /// The key.
    pub key: String,
    /// Where the key was written, if the front end knows (errors about the key point there).
    pub key_location: Option<L>,
    /// The value.
    pub value: RawValue<L>,
}

impl<L> RawEntry<L> {
    /// A new entry.
    ///
    /// ```
    /// let e = cc_description::RawEntry::new("radius", cc_description::RawValue::Text("9".into(), ()));
    /// assert_eq!(e.key, "radius");
    /// ```
    pub fn new(key: impl Into<String>, value: RawValue<L>) -> Self {
        Self { key: key.into(), key_location: None, value }
    }

    /// The same entry with the location of its key.
    ///
    /// ```
    /// let e = cc_description::RawEntry::new("radius", cc_description::RawValue::Number(9.0, 2)).with_key_location(1);
    /// assert_eq!(e.key_location, Some(1));
    /// ```
    #[must_use]
    pub fn with_key_location(mut self, location: L) -> Self {
        self.key_location = Some(location);
        self
    }
}

/// One item: `base`, `section`, `offset` or `tool`, with its entries.
///
/// ```
/// let item = cc_description::RawItem::new("offset", (), vec![]);
/// assert_eq!(item.kind, "offset");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RawItem<L> {
    /// The item's kind.
    pub kind: String,
    /// Where the item was written.
    pub location: L,
    /// Its entries (a section's `name` is one of them).
    pub entries: Vec<RawEntry<L>>,
}

impl<L> RawItem<L> {
    /// A new item.
    ///
    /// ```
    /// let item = cc_description::RawItem::new("tool", (), vec![]);
    /// assert!(item.entries.is_empty());
    /// ```
    pub fn new(kind: impl Into<String>, location: L, entries: Vec<RawEntry<L>>) -> Self {
        Self { kind: kind.into(), location, entries }
    }
}

/// A robot as written: its name, its items in order from the base, and any other
/// robot-level entries (which are errors).
///
/// ```
/// let r: cc_description::RawRobot<()> = cc_description::RawRobot { name: None, items: vec![], extra: vec![] };
/// assert!(cc_description::interpret(&r).0.is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RawRobot<L> {
    /// The robot's name and where it was written.
    pub name: Option<(String, L)>,
    /// The items, in the order written.
    pub items: Vec<RawItem<L>>,
    /// Robot-level entries other than the name and items (each is reported).
    pub extra: Vec<RawEntry<L>>,
}
