//! How a series looks: a colour from the palette, a stroke and a marker, so that two series
//! that coincide stay distinguishable.

use plotters::prelude::*;

/// The palette (Tableau 10's first eight colours); series take them in order unless a
/// [`Series::color`](super::Series::color) is set.
pub const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// How the points of a series are joined.
///
/// ```
/// use ccrobot::plot::{Series, Stroke};
/// assert_eq!(Series::new("a", vec![]).stroke, Stroke::Solid);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stroke {
    /// A solid line.
    #[default]
    Solid,
    /// Dashes of 8 pixels.
    Dashed,
    /// Dots every 6 pixels.
    Dotted,
    /// No line: the markers only.
    None,
}

/// The marker drawn on the points of a series (on every point of a short series or of one
/// without a line, on about 25 evenly spaced points of a long line).
///
/// ```
/// use ccrobot::plot::{Marker, Series};
/// assert_eq!(Series::new("a", vec![]).with_marker(Marker::Circle).marker, Marker::Circle);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Marker {
    /// No marker.
    #[default]
    None,
    /// An open circle.
    Circle,
    /// A diagonal cross.
    Cross,
    /// An open triangle.
    Triangle,
    /// An open square.
    Square,
}

/// The dash pattern and marker of the `i`-th of several curves of one panel: solid,
/// dashed, solid with circles, dotted with triangles, then again with crosses and squares.
///
/// ```
/// use ccrobot::plot::{Marker, Stroke, cycle_style};
/// assert_eq!(cycle_style(1), (Stroke::Dashed, Marker::None));
/// assert_ne!(cycle_style(2), cycle_style(3));
/// ```
#[must_use]
pub fn cycle_style(i: usize) -> (Stroke, Marker) {
    const STYLES: [(Stroke, Marker); 6] = [
        (Stroke::Solid, Marker::None),
        (Stroke::Dashed, Marker::None),
        (Stroke::Solid, Marker::Circle),
        (Stroke::Dotted, Marker::Triangle),
        (Stroke::Dashed, Marker::Cross),
        (Stroke::Dotted, Marker::Square),
    ];
    STYLES[i % STYLES.len()]
}

/// Runs `$body` with `$shape` bound to a function from a point to the element of `$marker`
/// at that point (one arm per marker kind, as each has its own element type); nothing for
/// [`Marker::None`].
macro_rules! with_marker_shape {
    ($marker:expr, $color:expr, |$shape:ident| $body:expr) => {{
        use plotters::prelude::{Circle, EmptyElement, PathElement, Rectangle};
        let style = $color.stroke_width(2);
        match $marker {
            $crate::plot::Marker::None => Ok(()),
            $crate::plot::Marker::Circle => {
                let $shape = |p| EmptyElement::at(p) + Circle::new((0, 0), 4, style);
                $body
            }
            $crate::plot::Marker::Cross => {
                let $shape = |p| {
                    EmptyElement::at(p)
                        + PathElement::new(vec![(-5, -5), (5, 5)], style)
                        + PathElement::new(vec![(-5, 5), (5, -5)], style)
                };
                $body
            }
            $crate::plot::Marker::Triangle => {
                let $shape = |p| EmptyElement::at(p) + PathElement::new(vec![(0, -5), (5, 4), (-5, 4), (0, -5)], style);
                $body
            }
            $crate::plot::Marker::Square => {
                let $shape = |p| EmptyElement::at(p) + Rectangle::new([(-4, -4), (4, 4)], style);
                $body
            }
        }
    }};
}
pub(crate) use with_marker_shape;

/// Which points of `n` carry a marker: all of a short series, every `n / 25`-th of a long
/// one (and the last).
pub(crate) fn marked(n: usize) -> impl Fn(usize) -> bool {
    let step = n.div_ceil(25).max(1);
    move |k| k % step == 0 || k + 1 == n
}
