//! Expand: the validated model into a robot type. The expansion names only `::cc_robot`
//! paths (re-exported there), so users depend on `cc-robot` alone.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::model::{Link, Pose, Robot, Section};
use crate::parse::{Declaration, Header};

/// A float literal, negatives parenthesised; the standard constants by name (so that
/// users' `clippy::approx_constant` stays quiet on expanded code).
fn lit(v: f64) -> TokenStream {
    use std::f64::consts as c;
    let named: [(f64, &str); 6] = [
        (c::PI, "PI"),
        (c::FRAC_PI_2, "FRAC_PI_2"),
        (c::FRAC_PI_3, "FRAC_PI_3"),
        (c::FRAC_PI_4, "FRAC_PI_4"),
        (c::FRAC_PI_6, "FRAC_PI_6"),
        (c::TAU, "TAU"),
    ];
    let magnitude = match named.iter().find(|(x, _)| *x == v.abs()) {
        Some((_, name)) => {
            let id = proc_macro2::Ident::new(name, proc_macro2::Span::call_site());
            quote!(::core::f64::consts::#id)
        }
        None => {
            let l = proc_macro2::Literal::f64_suffixed(v.abs());
            quote!(#l)
        }
    };
    if v.is_sign_negative() { quote!((-#magnitude)) } else { magnitude }
}

fn lits(v: &[f64]) -> TokenStream {
    let items = v.iter().map(|x| lit(*x));
    quote!([#(#items),*])
}

/// The 8 components `[rw, rx, ry, rz, dw, dx, dy, dz]` of a pose, `x = r + eps t r / 2`.
fn components(p: &Pose) -> [f64; 8] {
    let (w, x, y, z) = match (p.rotation, p.axis, p.angle) {
        (Some((r, _)), _, _) => {
            let n = r.iter().map(|v| v * v).sum::<f64>().sqrt();
            (r[0] / n, r[1] / n, r[2] / n, r[3] / n)
        }
        (None, Some((a, _)), Some((angle, _))) => {
            let n = a.iter().map(|v| v * v).sum::<f64>().sqrt();
            let (s, c) = (angle / 2.0).sin_cos();
            (c, s * a[0] / n, s * a[1] / n, s * a[2] / n)
        }
        _ => (1.0, 0.0, 0.0, 0.0),
    };
    let t = p.translation.map_or([0.0; 3], |t| t.0);
    // (0, t) (w, v) / 2 = (-t.v, w t + t x v) / 2
    let v = [x, y, z];
    let cross = [t[1] * v[2] - t[2] * v[1], t[2] * v[0] - t[0] * v[2], t[0] * v[1] - t[1] * v[0]];
    let dot = t[0] * v[0] + t[1] * v[1] + t[2] * v[2];
    [w, x, y, z, -dot / 2.0, (w * t[0] + cross[0]) / 2.0, (w * t[1] + cross[1]) / 2.0, (w * t[2] + cross[2]) / 2.0]
}

fn is_identity(p: &Pose) -> bool {
    components(p) == [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
}

fn pose_value(p: &Pose) -> TokenStream {
    let c = lits(&components(p));
    quote!(::cc_robot::macro_support::DualQuaternion::<f64>::from_array(#c))
}

/// Coordinate names, limits and the arc expression of one section starting at `at`.
struct SectionCode {
    names: Vec<String>,
    limits: Vec<[f64; 2]>,
    pose: TokenStream,
    after: TokenStream,
    description: TokenStream,
    straight: Vec<f64>,
}

fn section_code(s: &Section, at: usize) -> SectionCode {
    let name = s.name.to_string();
    let length = s.length.map_or(1.0, |l| l.0);
    let max_bending = s.max_bending.map_or(std::f64::consts::FRAC_PI_2, |m| m.0);
    let delta = s.delta.map_or([-std::f64::consts::PI, std::f64::consts::PI], |d| d.0);
    let (mut names, mut limits) = if s.uv {
        (vec![format!("{name}_u"), format!("{name}_v")], vec![[-max_bending, max_bending]; 2])
    } else {
        (vec![format!("{name}_phi"), format!("{name}_delta")], vec![[0.0, max_bending], delta])
    };
    let mut straight = vec![0.0, 0.0];
    let (i0, i1) = (at, at + 1);
    let mut next = at + 2;
    let length_expr = match s.extension {
        Some((r, _)) => {
            let i = next;
            next += 1;
            names.push(format!("{name}_length"));
            limits.push(r);
            straight.push(length);
            quote!(q[#i])
        }
        None => {
            let l = lit(length);
            quote!(S::from_f64(#l))
        }
    };
    let arc_fn = if s.uv { quote!(uv) } else { quote!(phi_delta) };
    let arc = quote!(::cc_robot::macro_support::Arc::#arc_fn(q[#i0], q[#i1], #length_expr));
    // `first`: the section starts the chain; otherwise it multiplies `x` (zeros exploited)
    let mut pose = quote!(#arc.pose());
    let mut after = quote!(#arc.after(&x));
    if let Some((r, _)) = s.twist {
        let i = next;
        names.push(format!("{name}_twist"));
        limits.push(r);
        straight.push(0.0);
        pose = quote!((#pose * ::cc_robot::macro_support::twist_pose(q[#i])));
        after = quote!((#after * ::cc_robot::macro_support::twist_pose(q[#i])));
    }
    let angles = lits(&s.tendons.as_ref().map_or(Vec::new(), |t| t.0.clone()));
    let radius = lit(s.radius.map_or(1.0, |r| r.0));
    let routing = if s.routing_through { quote!(Through) } else { quote!(PerSection) };
    let coordinates = if s.uv { quote!(BendingVector) } else { quote!(PhiDelta) };
    let opt = |r: Option<([f64; 2], proc_macro2::Span)>| match r {
        Some((v, _)) => {
            let v = lits(&v);
            quote!(::core::option::Option::Some(#v))
        }
        None => quote!(::core::option::Option::None),
    };
    let (extension, twist) = (opt(s.extension), opt(s.twist));
    let max_travel = match s.max_travel {
        Some((m, _)) => {
            let m = lit(m);
            quote!(::core::option::Option::Some(#m))
        }
        None => quote!(::core::option::Option::None),
    };
    let (l, mb, d) = (lit(length), lit(max_bending), lits(&delta));
    let description = quote! {
        ::cc_robot::Link::Section(::cc_robot::Section {
            name: ::std::string::String::from(#name),
            length: #l,
            coordinates: ::cc_robot::Coordinates::#coordinates,
            max_bending: #mb,
            delta_range: #d,
            extension: #extension,
            twist: #twist,
            tendons: ::cc_robot::TendonLayout {
                angles: ::std::vec::Vec::from(#angles),
                radius: #radius,
                routing: ::cc_robot::Routing::#routing,
                max_travel: #max_travel,
            },
        })
    };
    SectionCode { names, limits, pose, after, description, straight }
}

/// The robot type, its configuration type and its `Kinematics` implementation.
pub fn expand(d: &Declaration, robot: &Robot) -> TokenStream {
    let (attrs, vis, name) = (&d.attrs, &d.vis, &d.name);
    let config = format_ident!("{}Configuration", name);
    let name_str = name.to_string();
    let mut at = 0;
    let mut names = Vec::new();
    let mut limits = Vec::new();
    let mut straight = Vec::new();
    let mut steps = Vec::new();
    let mut links = Vec::new();
    let mut first = is_identity(&robot.base);
    if !first {
        let b = pose_value(&robot.base);
        steps.push(quote!(let x = #b.map(S::from_f64);));
    }
    for link in &robot.links {
        match link {
            Link::Section(s) => {
                let code = section_code(s, at);
                at += code.names.len();
                let (p, a) = (code.pose, code.after);
                steps.push(if first { quote!(let x = #p;) } else { quote!(let x = #a;) });
                first = false;
                names.extend(code.names);
                limits.extend(code.limits);
                straight.extend(code.straight);
                links.push(code.description);
            }
            Link::Offset(o) => {
                let v = pose_value(o);
                steps.push(if first {
                    quote!(let x = #v.map(S::from_f64);)
                } else {
                    quote!(let x = x * #v.map(S::from_f64);)
                });
                first = false;
                links.push(quote!(::cc_robot::Link::Offset(#v)));
            }
        }
    }
    if !is_identity(&robot.tool) {
        let t = pose_value(&robot.tool);
        steps.push(quote!(let x = x * #t.map(S::from_f64);));
    }
    let dof = at;
    let fields: Vec<_> = names.iter().map(|n| format_ident!("{}", n)).collect();
    let field_docs: Vec<String> = names
        .iter()
        .map(|n| {
            let unit = if n.ends_with("_length") { "mm" } else { "rad" };
            format!("`{n}` ({unit}).")
        })
        .collect();
    let indices: Vec<usize> = (0..dof).collect();
    let limit_tokens = limits.iter().map(|l| lits(l));
    let straight_tokens = straight.iter().map(|v| lit(*v));
    let (base, tool) = (pose_value(&robot.base), pose_value(&robot.tool));
    let config_doc = format!("A configuration of [`{name_str}`], one named field per coordinate.");
    quote! {
        #(#attrs)*
        #vis struct #name;

        impl #name {
            /// Number of coordinates.
            pub const DOF: usize = #dof;
            /// Coordinate names, in order (`section_phi`, `section_delta`, ...).
            pub const COORDINATES: [&'static str; #dof] = [#(#names),*];
            /// Box limits `[min, max]` of every coordinate (rad; mm for lengths).
            pub const LIMITS: [[f64; 2]; #dof] = [#(#limit_tokens),*];

            /// The same robot as a runtime [`Chain`](::cc_robot::Chain) (for robot files,
            /// comparisons, and the solvers' limits and tendons).
            #[must_use]
            pub fn to_chain(&self) -> ::cc_robot::Chain {
                ::cc_robot::macro_support::chain_from_validated_parts(
                    #name_str,
                    #base,
                    ::std::vec![#(#links),*],
                    #tool,
                )
            }

            /// The tip pose of a typed configuration.
            #[must_use]
            pub fn tip(&self, q: &#config) -> ::cc_robot::macro_support::DualQuaternion<f64> {
                self.fixed_pose(&q.to_array())
            }

            /// The tip pose for a fixed-size coordinate array (no checks needed: the length is
            /// the type's; non-finite input gives non-finite output).
            #[inline]
            #[must_use]
            pub fn fixed_pose<S: ::cc_robot::macro_support::Scalar>(&self, q: &[S; #dof]) -> ::cc_robot::macro_support::DualQuaternion<S> {
                #(#steps)*
                x
            }
        }

        #[doc = #config_doc]
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        #vis struct #config {
            #(#[doc = #field_docs] pub #fields: f64,)*
        }

        impl #config {
            /// As an array in coordinate order.
            #[must_use]
            pub fn to_array(&self) -> [f64; #dof] {
                [#(self.#fields),*]
            }
            /// From an array in coordinate order.
            #[must_use]
            pub fn from_array(q: [f64; #dof]) -> Self {
                Self { #(#fields: q[#indices]),* }
            }
            /// The straight configuration (rest lengths).
            #[must_use]
            pub fn straight() -> Self {
                Self::from_array([#(#straight_tokens),*])
            }
        }

        impl ::cc_robot::Kinematics for #name {
            fn dof(&self) -> usize {
                #dof
            }
            fn model_name(&self) -> &str {
                #name_str
            }
            #[inline]
            fn pose<S: ::cc_robot::macro_support::Scalar>(&self, q: &[S]) -> ::core::result::Result<::cc_robot::macro_support::DualQuaternion<S>, ::cc_robot::RobotError> {
                ::cc_robot::macro_support::check_configuration(q, #dof)?;
                let q: &[S; #dof] = match q.try_into() {
                    ::core::result::Result::Ok(a) => a,
                    ::core::result::Result::Err(_) => return ::core::result::Result::Err(::cc_robot::macro_support::declaration_error()),
                };
                ::core::result::Result::Ok(self.fixed_pose(q))
            }
            fn description(&self) -> ::cc_robot::macro_support::Cow<'_, ::cc_robot::Chain> {
                ::cc_robot::macro_support::Cow::Owned(self.to_chain())
            }
            fn bending_vector_model(&self) -> ::core::option::Option<::cc_robot::Chain> {
                ::core::option::Option::Some(self.to_chain().with_coordinates(::cc_robot::Coordinates::BendingVector))
            }
        }
    }
}

/// After an error: the type with no coordinates, so that uses of it do not add errors.
pub fn fallback(h: &Header) -> TokenStream {
    let (attrs, vis, name) = (&h.attrs, &h.vis, &h.name);
    let name_str = name.to_string();
    quote! {
        #(#attrs)*
        #vis struct #name;
        impl ::cc_robot::Kinematics for #name {
            fn dof(&self) -> usize { 0 }
            fn model_name(&self) -> &str { #name_str }
            fn pose<S: ::cc_robot::macro_support::Scalar>(&self, _q: &[S]) -> ::core::result::Result<::cc_robot::macro_support::DualQuaternion<S>, ::cc_robot::RobotError> {
                ::core::result::Result::Err(::cc_robot::macro_support::declaration_error())
            }
            fn description(&self) -> ::cc_robot::macro_support::Cow<'_, ::cc_robot::Chain> {
                ::cc_robot::macro_support::Cow::Owned(::cc_robot::macro_support::chain_from_validated_parts(
                    #name_str,
                    ::cc_robot::macro_support::DualQuaternion::identity(),
                    ::std::vec::Vec::new(),
                    ::cc_robot::macro_support::DualQuaternion::identity(),
                ))
            }
        }
    }
}
