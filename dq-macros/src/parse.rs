//! Parse: the declaration's tokens into the description's raw form, each value keeping its
//! tokens (so an error spans the whole offending value). No meaning is attached here: the
//! keys, words, numbers and rules are `cc-description`'s, shared with robot files.
//!
//! ```text
//! declaration := attribute* visibility 'struct' Ident '{' item* '}'
//! item        := Ident Ident? '{' (key ':' value),* ','? '}'     (section NAME, offset, base, tool)
//! value       := '[' (tokens),* ']' | tokens                      (up to the next top-level ',')
//! ```

use cc_description::{RawEntry, RawItem, RawRobot, RawValue};
use proc_macro2::{TokenStream, TokenTree};
use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, Token, Visibility, braced, bracketed};

/// The whole declaration.
pub struct Declaration {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub raw: RawRobot<TokenStream>,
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
        let _rest: TokenStream = input.parse()?;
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
            items.push(item(&body)?);
            while body.peek(Token![;]) || body.peek(Token![,]) {
                let _ = body.parse::<TokenTree>()?;
            }
        }
        if !input.is_empty() {
            return Err(input.error("unexpected tokens after the robot declaration"));
        }
        let raw = RawRobot { name: Some((name.to_string(), name.to_token_stream())), items, extra: Vec::new() };
        Ok(Self { attrs, vis, name, raw })
    }
}

fn item(input: ParseStream) -> syn::Result<RawItem<TokenStream>> {
    let kind: Ident = input.parse()?;
    let mut entries = Vec::new();
    let mut location = kind.to_token_stream();
    if input.peek(Ident) {
        let name: Ident = input.parse()?;
        location.extend(name.to_token_stream());
        entries.push(RawEntry::new("name", RawValue::Text(name.to_string(), name.to_token_stream())));
    }
    if !input.peek(syn::token::Brace) {
        return Err(input.error(format!("expected `{{ key: value, ... }}` after `{kind}`")));
    }
    let block;
    braced!(block in input);
    while !block.is_empty() {
        let key: Ident = block.parse()?;
        block.parse::<Token![:]>()?;
        entries.push(RawEntry::new(key.to_string(), value(&block)?).with_key_location(key.to_token_stream()));
        if block.is_empty() {
            break;
        }
        block.parse::<Token![,]>()?;
    }
    Ok(RawItem::new(kind.to_string(), location, entries))
}

/// The tokens up to the next top-level `,` (or the end).
fn tokens(input: ParseStream) -> syn::Result<TokenStream> {
    let mut out = TokenStream::new();
    while !input.is_empty() && !input.peek(Token![,]) {
        out.extend([input.parse::<TokenTree>()?]);
    }
    if out.is_empty() {
        return Err(input.error("expected a value"));
    }
    Ok(out)
}

fn text(tokens: TokenStream) -> RawValue<TokenStream> {
    RawValue::Text(tokens.to_string(), tokens)
}

fn value(input: ParseStream) -> syn::Result<RawValue<TokenStream>> {
    if input.peek(syn::token::Bracket) {
        let whole = input.fork().parse::<TokenTree>()?.to_token_stream();
        let list;
        bracketed!(list in input);
        let mut values = Vec::new();
        while !list.is_empty() {
            values.push(text(tokens(&list)?));
            if list.is_empty() {
                break;
            }
            list.parse::<Token![,]>()?;
        }
        return Ok(RawValue::List(values, whole));
    }
    Ok(text(tokens(input)?))
}
