//! The `continuum_robot!` macro (work in progress).
use proc_macro::TokenStream;
/// Declares a continuum robot type (not implemented yet).
#[proc_macro]
pub fn continuum_robot(_i: TokenStream) -> TokenStream {
    TokenStream::new()
}
