//! `Display` for quaternions (`w + xi + yj + zk`), dual quaternions (`(r) + ε(d)`) and dual
//! numbers (`re + [eps]ε`); the format's precision applies to every component.
//!
//! ```
//! use dq_core::{Dual, DualQuaternion, Quaternion};
//! assert_eq!(Quaternion::new(1.0, -2.0, 0.5, 0.0).to_string(), "1 - 2i + 0.5j + 0k");
//! assert_eq!(format!("{:.1}", DualQuaternion::from_translation([2.0, 0.0, 0.0])), "(1.0 + 0.0i + 0.0j + 0.0k) + ε(0.0 + 1.0i + 0.0j + 0.0k)");
//! assert_eq!(Dual::new(3.0, [1.0]).to_string(), "3 + [1]ε");
//! ```

use core::fmt::{Display, Formatter, Result};

use crate::ad::DualVec;
use crate::algebra::{DualQuaternion, Quaternion};
use crate::scalar::Scalar;

fn component<S: Scalar + Display>(f: &mut Formatter<'_>, v: S, unit: &str, first: bool) -> Result {
    let negative = v < S::zero();
    let magnitude = if negative { -v } else { v };
    let sign = match (first, negative) {
        (true, true) => "-",
        (true, false) => "",
        (false, true) => " - ",
        (false, false) => " + ",
    };
    f.write_str(sign)?;
    match f.precision() {
        Some(p) => write!(f, "{magnitude:.p$}{unit}"),
        None => write!(f, "{magnitude}{unit}"),
    }
}

impl<S: Scalar + Display> Display for Quaternion<S> {
    fn fmt(&self, f: &mut Formatter<'_>) -> Result {
        component(f, self.w, "", true)?;
        component(f, self.x, "i", false)?;
        component(f, self.y, "j", false)?;
        component(f, self.z, "k", false)
    }
}

impl<S: Scalar + Display> Display for DualQuaternion<S> {
    fn fmt(&self, f: &mut Formatter<'_>) -> Result {
        f.write_str("(")?;
        Display::fmt(&self.real, f)?;
        f.write_str(") + ε(")?;
        Display::fmt(&self.dual, f)?;
        f.write_str(")")
    }
}

impl<T: Scalar + Display, const N: usize> Display for DualVec<T, N> {
    fn fmt(&self, f: &mut Formatter<'_>) -> Result {
        Display::fmt(&self.re, f)?;
        f.write_str(" + [")?;
        for (i, e) in self.eps.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            Display::fmt(e, f)?;
        }
        f.write_str("]ε")
    }
}
