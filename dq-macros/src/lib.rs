use proc_macro::TokenStream;
#[proc_macro]
pub fn continuum_robot(_i: TokenStream) -> TokenStream {
    TokenStream::new()
}
