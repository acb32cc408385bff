//! Parse: the declaration's tokens into a raw syntax tree (no meaning attached yet).
//!
//! ```text
//! declaration := attribute* visibility 'struct' Ident '{' item* '}'
//! item        := ('base' | 'tool' | 'offset') block | 'section' Ident block
//! block       := '{' (key ':' value),* ','? '}'
//! value       := number | '[' number,* ']' | Ident
//! number      := '-'? (float | integer | 'pi' (('/' | '*') (float | integer))?)
//! ```

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, Token, Visibility, braced, bracketed};

/// The whole declaration.
pub struct Declaration {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub items: Vec<RawItem>,
}

/// `kind [name] { entries }`.
pub struct RawItem {
    pub kind: Ident,
    pub name: Option<Ident>,
    pub entries: Vec<Entry>,
}

/// `key: value`.
pub struct Entry {
    pub key: Ident,
    pub value: Value,
}

/// A value.
pub enum Value {
    Number(f64, Span),
    List(Vec<(f64, Span)>, Span),
    Word(Ident),
}

impl Value {
    pub fn span(&self) -> Span {
        match self {
            Value::Number(_, s) | Value::List(_, s) => *s,
            Value::Word(i) => i.span(),
        }
    }
}

/// Parses only the attributes, visibility and name (to emit a fallback type on errors).
pub struct Header {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
}

impl Parse for Header {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        input.parse::<Token![struct]>()?;
        let name: Ident = input.parse()?;
        let _rest: proc_macro2::TokenStream = input.parse()?;
        Ok(Self { attrs, vis, name })
    }
}

impl Parse for Declaration {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        input.parse::<Token![struct]>()?;
        let name: Ident = input.parse()?;
        let body;
        braced!(body in input);
        let mut items = Vec::new();
        while !body.is_empty() {
            items.push(body.parse()?);
            while body.peek(Token![;]) || body.peek(Token![,]) {
                let _ = body.parse::<proc_macro2::TokenTree>()?;
            }
        }
        if !input.is_empty() {
            return Err(input.error("unexpected tokens after the robot declaration"));
        }
        Ok(Self { attrs, vis, name, items })
    }
}

impl Parse for RawItem {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let kind: Ident = input.parse()?;
        if !["section", "offset", "base", "tool"].iter().any(|k| kind == k) {
            return Err(syn::Error::new(
                kind.span(),
                format!(
                    "unknown item `{kind}`; allowed: `section NAME {{ .. }}`, `offset {{ .. }}`, `base {{ .. }}`, `tool {{ .. }}`"
                ),
            ));
        }
        let name = if kind == "section" { Some(input.parse::<Ident>()?) } else { None };
        if !input.peek(syn::token::Brace) {
            return Err(input.error(format!("expected `{{ key: value, ... }}` after `{kind}`")));
        }
        let block;
        braced!(block in input);
        let mut entries = Vec::new();
        while !block.is_empty() {
            let key: Ident = block.parse()?;
            block.parse::<Token![:]>()?;
            let value = parse_value(&block)?;
            entries.push(Entry { key, value });
            if block.is_empty() {
                break;
            }
            block.parse::<Token![,]>()?;
        }
        Ok(Self { kind, name, entries })
    }
}

fn parse_value(input: ParseStream) -> syn::Result<Value> {
    if input.peek(syn::token::Bracket) {
        let span = input.span();
        let list;
        bracketed!(list in input);
        let mut values = Vec::new();
        while !list.is_empty() {
            let s = list.span();
            values.push((parse_number(&list)?, s));
            if list.is_empty() {
                break;
            }
            list.parse::<Token![,]>()?;
        }
        return Ok(Value::List(values, span));
    }
    if input.peek(Ident) && !input.peek(pi) {
        return Ok(Value::Word(input.parse()?));
    }
    let span = input.span();
    Ok(Value::Number(parse_number(input)?, span))
}

syn::custom_keyword!(pi);

fn parse_number(input: ParseStream) -> syn::Result<f64> {
    let negative = input.parse::<Option<Token![-]>>()?.is_some();
    let magnitude = if input.peek(pi) {
        input.parse::<pi>()?;
        let mut v = std::f64::consts::PI;
        if input.peek(Token![/]) {
            input.parse::<Token![/]>()?;
            v /= literal(input)?;
        } else if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            v *= literal(input)?;
        }
        v
    } else {
        literal(input)?
    };
    Ok(if negative { -magnitude } else { magnitude })
}

fn literal(input: ParseStream) -> syn::Result<f64> {
    let lookahead = input.lookahead1();
    if lookahead.peek(syn::LitFloat) {
        input.parse::<syn::LitFloat>()?.base10_parse()
    } else if lookahead.peek(syn::LitInt) {
        input.parse::<syn::LitInt>()?.base10_parse::<f64>()
    } else {
        Err(syn::Error::new(input.span(), "expected a number (mm or rad), such as `480.0`, `-0.5` or `pi / 2`"))
    }
}
