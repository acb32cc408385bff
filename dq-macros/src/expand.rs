//! Expand: a validated description into a robot type. The expansion names only `::cc_robot`
//! paths (re-exported there), so users depend on `cc-robot` alone. The coordinate layout,
//! limits and straight configuration come from the description, as for runtime chains.

use cc_description::{
    Coordinates, DhRow, JointMotion, JointPlacement, JointSpec, LinkSpec, PoseSpec, RobotSpec, SectionSpec,
};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::parse::{Declaration, Header};

/// A float literal, negatives parenthesised; the standard constants by name (so that
/// users' `clippy::approx_constant` stays quiet on expanded code).
fn lit(v: f64) -> TokenStream {
    use std::f64::consts as c;
    let named: [(f64, &str); 10] = [
        (c::PI, "PI"),
        (c::FRAC_PI_2, "FRAC_PI_2"),
        (c::FRAC_PI_3, "FRAC_PI_3"),
        (c::FRAC_PI_4, "FRAC_PI_4"),
        (c::FRAC_PI_6, "FRAC_PI_6"),
        (c::FRAC_PI_8, "FRAC_PI_8"),
        (c::TAU, "TAU"),
        (c::FRAC_1_SQRT_2, "FRAC_1_SQRT_2"),
        (c::SQRT_2, "SQRT_2"),
        (c::FRAC_2_PI, "FRAC_2_PI"),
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

fn option(r: Option<[f64; 2]>) -> TokenStream {
    match r {
        Some(v) => {
            let v = lits(&v);
            quote!(::core::option::Option::Some(#v))
        }
        None => quote!(::core::option::Option::None),
    }
}

fn pose_value(p: &PoseSpec) -> TokenStream {
    let c = lits(&p.components());
    quote!(::cc_robot::macro_support::DualQuaternion::<f64>::from_array(#c))
}

fn pose_spec(p: &PoseSpec) -> TokenStream {
    let (t, r) = (lits(&p.translation), lits(&p.rotation));
    quote!(::cc_robot::macro_support::PoseSpec { translation: #t, rotation: #r })
}

/// `Some(x)` or `None` as tokens.
fn option_number(value: Option<f64>) -> TokenStream {
    match value {
        Some(m) => {
            let m = lit(m);
            quote!(::core::option::Option::Some(#m))
        }
        None => quote!(::core::option::Option::None),
    }
}

fn section_spec(s: &SectionSpec) -> TokenStream {
    let name = &s.name;
    let (length, max_bending, delta) = (lit(s.length), lit(s.max_bending), lits(&s.delta));
    let coordinates = match s.coordinates {
        Coordinates::PhiDelta => quote!(PhiDelta),
        Coordinates::BendingVector => quote!(BendingVector),
    };
    let routing = match s.tendons.routing {
        cc_description::Routing::PerSection => quote!(PerSection),
        cc_description::Routing::Through => quote!(Through),
    };
    let (extension, twist) = (option(s.extension), option(s.twist));
    let (angles, radius) = (lits(&s.tendons.angles), lit(s.tendons.radius));
    let max_travel = option_number(s.tendons.max_travel);
    let mechanics = match &s.mechanics {
        Some(m) => {
            let (e, g) = (lit(m.youngs_modulus), lit(m.shear_modulus));
            let (r, ri, disks) = (lit(m.backbone_radius), lit(m.backbone_inner_radius), m.disks);
            let density = option_number(m.density);
            let (compliance, pretension) = (lit(m.tendon_compliance), lit(m.pretension));
            let motor_distance = lit(m.motor_distance);
            quote!(::core::option::Option::Some(::cc_robot::macro_support::Mechanics {
                youngs_modulus: #e,
                shear_modulus: #g,
                backbone_radius: #r,
                backbone_inner_radius: #ri,
                disks: #disks,
                density: #density,
                tendon_compliance: #compliance,
                pretension: #pretension,
                motor_distance: #motor_distance,
            }))
        }
        None => quote!(::core::option::Option::None),
    };
    quote! {
        ::cc_robot::macro_support::LinkSpec::Section(::cc_robot::macro_support::SectionSpec {
            name: ::std::string::String::from(#name),
            length: #length,
            coordinates: ::cc_robot::macro_support::Coordinates::#coordinates,
            max_bending: #max_bending,
            delta: #delta,
            extension: #extension,
            twist: #twist,
            tendons: ::cc_robot::macro_support::TendonLayout {
                angles: ::std::vec::Vec::from(#angles),
                radius: #radius,
                routing: ::cc_robot::macro_support::Routing::#routing,
                max_travel: #max_travel,
            },
            mechanics: #mechanics,
        })
    }
}

fn joint_spec(j: &JointSpec) -> TokenStream {
    let name = &j.name;
    let motion = match j.motion {
        JointMotion::Revolute => quote!(Revolute),
        JointMotion::Prismatic => quote!(Prismatic),
    };
    let limits = lits(&j.limits);
    let row = |r: &DhRow| {
        let (theta, d, a, alpha) = (lit(r.theta), lit(r.d), lit(r.a), lit(r.alpha));
        quote!(::cc_robot::macro_support::DhRow { theta: #theta, d: #d, a: #a, alpha: #alpha })
    };
    let placement = match &j.placement {
        JointPlacement::Axis(a) => {
            let a = lits(a);
            quote!(::cc_robot::macro_support::JointPlacement::Axis(#a))
        }
        JointPlacement::Dh(r) => {
            let r = row(r);
            quote!(::cc_robot::macro_support::JointPlacement::Dh(#r))
        }
        JointPlacement::ModifiedDh(r) => {
            let r = row(r);
            quote!(::cc_robot::macro_support::JointPlacement::ModifiedDh(#r))
        }
        JointPlacement::Origin { origin, axis } => {
            let (origin, axis) = (pose_spec(origin), lits(axis));
            quote!(::cc_robot::macro_support::JointPlacement::Origin { origin: #origin, axis: #axis })
        }
    };
    quote! {
        ::cc_robot::macro_support::LinkSpec::Joint(::cc_robot::macro_support::JointSpec {
            name: ::std::string::String::from(#name),
            motion: ::cc_robot::macro_support::JointMotion::#motion,
            placement: #placement,
            limits: #limits,
        })
    }
}

/// The statements of the tip pose, with each section read in `coordinates` (its own when `None`).
fn pose_steps(spec: &RobotSpec, coordinates: Option<Coordinates>) -> Vec<TokenStream> {
    let mut steps = Vec::new();
    let mut first = spec.base.is_identity();
    if !first {
        let b = pose_value(&spec.base);
        steps.push(quote!(let x = #b.map(S::from_f64);));
    }
    let mut at = 0;
    // the first arc, while `x` is exactly that untwisted arc
    let mut pending_arc = None;
    for link in &spec.links {
        match link {
            LinkSpec::Section(s) => {
                let layout = s.layout();
                let (i0, i1) = (at, at + 1);
                let length = match layout.length_index() {
                    Some(i) => {
                        let i = at + i;
                        quote!(q[#i])
                    }
                    None => {
                        let l = lit(s.length);
                        quote!(S::from_f64(#l))
                    }
                };
                let arc_fn = match coordinates.unwrap_or(s.coordinates) {
                    Coordinates::PhiDelta => quote!(phi_delta),
                    Coordinates::BendingVector => quote!(uv),
                };
                let arc = quote!(::cc_robot::macro_support::ArcPose::#arc_fn(q[#i0], q[#i1], #length));
                // the first section starts the chain; the second, after an untwisted first,
                // composes arc by arc (the zeros of both); the others multiply `x`
                let arc_name = format_ident!("arc_{}", at);
                steps.push(quote!(let #arc_name = #arc;));
                let twist = layout.twist_index().map(|i| at + i);
                at += layout.dof();
                if first && twist.is_none() {
                    // `x` is this arc: written when a link that is not a section needs it
                    pending_arc = Some(arc_name);
                    first = false;
                    continue;
                }
                let mut pose = match (first, pending_arc.take()) {
                    (true, _) => quote!(#arc_name.pose()),
                    (false, Some(previous)) => quote!(#previous.then(&#arc_name)),
                    (false, None) => quote!(#arc_name.after(&x)),
                };
                if let Some(i) = twist {
                    pose = quote!((#pose * ::cc_robot::macro_support::twist_pose(q[#i])));
                }
                steps.push(quote!(let x = #pose;));
            }
            LinkSpec::Joint(j) => {
                write_pending_arc(&mut steps, &mut pending_arc);
                let (axis, before, after) = j.parts();
                let axis = lits(&axis);
                let motion = match j.motion {
                    JointMotion::Revolute => quote!(::cc_robot::macro_support::revolute(#axis, q[#at])),
                    JointMotion::Prismatic => quote!(::cc_robot::macro_support::prismatic(#axis, q[#at])),
                };
                let mut pose = motion;
                if let Some(b) = before {
                    let b = pose_value(&b);
                    pose = quote!(#b.map(S::from_f64) * #pose);
                }
                if let Some(a) = after {
                    let a = pose_value(&a);
                    pose = quote!(#pose * #a.map(S::from_f64));
                }
                steps.push(if first { quote!(let x = #pose;) } else { quote!(let x = x * #pose;) });
                at += 1;
            }
            LinkSpec::Offset(o) => {
                write_pending_arc(&mut steps, &mut pending_arc);
                let v = pose_value(o);
                steps.push(if first {
                    quote!(let x = #v.map(S::from_f64);)
                } else {
                    quote!(let x = x * #v.map(S::from_f64);)
                });
            }
        }
        first = false;
    }
    write_pending_arc(&mut steps, &mut pending_arc);
    if !spec.tool.is_identity() {
        let t = pose_value(&spec.tool);
        steps.push(quote!(let x = x * #t.map(S::from_f64);));
    }
    steps
}

/// `let x = arc.pose();` for a first arc not yet written into `x`.
fn write_pending_arc(steps: &mut Vec<TokenStream>, pending_arc: &mut Option<proc_macro2::Ident>) {
    if let Some(arc) = pending_arc.take() {
        steps.push(quote!(let x = #arc.pose();));
    }
}

/// The robot type, its configuration type and its `Kinematics` implementation.
pub fn expand(d: &Declaration, spec: &RobotSpec) -> TokenStream {
    let (attrs, vis, name) = (&d.attrs, &d.vis, &d.name);
    let config = format_ident!("{}Configuration", name);
    let name_str = name.to_string();
    let mut names = Vec::new();
    let mut units = Vec::new();
    let mut limits = Vec::new();
    let mut straight = Vec::new();
    for link in &spec.links {
        match link {
            LinkSpec::Section(s) => {
                for role in s.layout().roles() {
                    names.push(format!("{}_{}", s.name, role.word()));
                    units.push(role.unit());
                }
                limits.extend(s.limits());
                straight.extend(s.straight());
            }
            LinkSpec::Joint(j) => {
                names.push(j.name.clone());
                units.push(j.motion.unit());
                limits.push(j.limits);
                // at 0, or at the limit nearer to it (as `ConfigurationSpace::straight`)
                straight.push(0.0_f64.clamp(j.limits[0], j.limits[1]));
            }
            LinkSpec::Offset(_) => {}
        }
    }
    let dof = names.len();
    let own = pose_steps(spec, None);
    let uv = pose_steps(spec, Some(Coordinates::BendingVector));
    let fields: Vec<_> = names.iter().map(|n| format_ident!("{}", n)).collect();
    let field_docs: Vec<String> = names.iter().zip(&units).map(|(n, u)| format!("`{n}` ({u}).")).collect();
    let indices: Vec<usize> = (0..dof).collect();
    let limit_tokens = limits.iter().map(|l| lits(l));
    let straight_tokens = straight.iter().map(|v| lit(*v));
    let links = spec.links.iter().map(|l| match l {
        LinkSpec::Section(s) => section_spec(s),
        LinkSpec::Joint(j) => joint_spec(j),
        LinkSpec::Offset(p) => {
            let p = pose_spec(p);
            quote!(::cc_robot::macro_support::LinkSpec::Offset(#p))
        }
    });
    let (base, tool) = (pose_spec(&spec.base), pose_spec(&spec.tool));
    let config_doc = format!(
        "A configuration of [`{name_str}`], one named field per coordinate; `Default` is the straight configuration at rest lengths."
    );
    quote! {
        #(#attrs)*
        #vis struct #name;

        // the literals are the declaration's numbers, exactly; some are close to std constants
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl #name {
            /// Number of coordinates.
            pub const DOF: usize = #dof;
            /// Coordinate names, in order (`section_phi`, `section_delta`, ...).
            pub const COORDINATES: [&'static str; #dof] = [#(#names),*];
            /// Box limits `[min, max]` of every coordinate (rad; mm for lengths).
            pub const LIMITS: [[f64; 2]; #dof] = [#(#limit_tokens),*];

            /// The robot description (the same one a robot file of this robot gives).
            #[must_use]
            pub fn spec() -> ::cc_robot::macro_support::RobotSpec {
                ::cc_robot::macro_support::RobotSpec {
                    name: ::std::string::String::from(#name_str),
                    base: #base,
                    links: ::std::vec![#(#links),*],
                    tool: #tool,
                }
            }

            /// The same robot as a runtime [`Chain`](::cc_robot::Chain).
            #[must_use]
            pub fn to_chain(&self) -> ::cc_robot::Chain {
                ::cc_robot::macro_support::chain_from_validated(Self::spec())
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
                #(#own)*
                x
            }

            /// The tip pose with every section's bending read as the bending vector `(u, v)`
            /// (analytic at straight; the solvers iterate here).
            #[inline]
            #[must_use]
            pub fn fixed_pose_bending_vector<S: ::cc_robot::macro_support::Scalar>(&self, q: &[S; #dof]) -> ::cc_robot::macro_support::DualQuaternion<S> {
                #(#uv)*
                x
            }
        }

        #[doc = #config_doc]
        #[derive(Debug, Clone, Copy, PartialEq)]
        #vis struct #config {
            #(#[doc = #field_docs] pub #fields: f64,)*
        }

        impl ::core::default::Default for #config {
            fn default() -> Self {
                Self::straight()
            }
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
            fn model_name(&self) -> &str {
                #name_str
            }
            fn space(&self) -> &::cc_robot::ConfigurationSpace {
                static SPACE: ::cc_robot::macro_support::LazyLock<::cc_robot::ConfigurationSpace> =
                    ::cc_robot::macro_support::LazyLock::new(|| ::cc_robot::macro_support::space_from_validated(&#name::spec()));
                &SPACE
            }
            fn dof(&self) -> usize {
                #dof
            }
            #[inline]
            fn pose<S: ::cc_robot::macro_support::Scalar>(&self, q: &[S]) -> ::core::result::Result<::cc_robot::macro_support::DualQuaternion<S>, ::cc_robot::RobotError> {
                ::cc_robot::macro_support::check_configuration(q, #dof)?;
                match q.try_into() {
                    ::core::result::Result::Ok(a) => ::core::result::Result::Ok(self.fixed_pose(a)),
                    ::core::result::Result::Err(_) => ::core::result::Result::Err(::cc_robot::macro_support::declaration_error()),
                }
            }
            fn has_bending_vector_form(&self) -> bool {
                true
            }
            fn as_chain(&self) -> ::core::option::Option<&::cc_robot::Chain> {
                static CHAIN: ::cc_robot::macro_support::LazyLock<::cc_robot::Chain> =
                    ::cc_robot::macro_support::LazyLock::new(|| ::cc_robot::macro_support::chain_from_validated(#name::spec()));
                ::core::option::Option::Some(&CHAIN)
            }
            #[inline]
            fn pose_bending_vector<S: ::cc_robot::macro_support::Scalar>(&self, q: &[S]) -> ::core::result::Result<::cc_robot::macro_support::DualQuaternion<S>, ::cc_robot::RobotError> {
                ::cc_robot::macro_support::check_configuration(q, #dof)?;
                match q.try_into() {
                    ::core::result::Result::Ok(a) => ::core::result::Result::Ok(self.fixed_pose_bending_vector(a)),
                    ::core::result::Result::Err(_) => ::core::result::Result::Err(::cc_robot::macro_support::declaration_error()),
                }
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
            fn model_name(&self) -> &str { #name_str }
            fn space(&self) -> &::cc_robot::ConfigurationSpace {
                ::cc_robot::macro_support::empty_space()
            }
            fn pose<S: ::cc_robot::macro_support::Scalar>(&self, _q: &[S]) -> ::core::result::Result<::cc_robot::macro_support::DualQuaternion<S>, ::cc_robot::RobotError> {
                ::core::result::Result::Err(::cc_robot::macro_support::declaration_error())
            }
        }
    }
}
