//! Legends drawn beside the data, never on it: one entry per series (its stroke and marker
//! as drawn), wrapped to the strip's width, then notes in grey.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::{COLORS, Marker, Stroke, with_marker_shape};

/// Pixels per character of the 12-pixel legend font (DejaVu Sans averages about 6.6).
const CHAR: f64 = 6.8;
/// Pixels before an entry's text: its line sample.
const SAMPLE: i32 = 40;
/// Pixels per line of text.
const LINE: i32 = 15;

/// One legend entry.
pub(crate) struct Entry<'a> {
    pub text: &'a str,
    pub color: RGBColor,
    pub stroke: Stroke,
    pub marker: Marker,
}

/// The width in pixels a legend of `texts` asks for, at most `max`.
pub(crate) fn width(texts: &[&str], max: u32) -> u32 {
    let longest = texts.iter().map(|t| t.chars().count()).max().unwrap_or(0);
    ((longest as f64 * CHAR) as u32 + SAMPLE as u32 + 12).min(max)
}

/// `text` broken at spaces into lines of at most `chars` characters.
pub(crate) fn wrap(text: &str, chars: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= chars => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_owned()),
        }
    }
    lines
}

/// Draws `entries` and then `notes` from the top of `area`, starting `top` pixels down.
pub(crate) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry<'_>],
    notes: &[String],
    top: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let chars = ((f64::from(area.dim_in_pixel().0) - f64::from(SAMPLE) - 8.0) / CHAR).max(8.0) as usize;
    let font = ("sans-serif", 12).into_font();
    let mut y = top;
    for e in entries {
        let mid = y + LINE / 2 - 1;
        let style = e.color.stroke_width(2);
        match e.stroke {
            Stroke::Solid => area.draw(&PathElement::new(vec![(4, mid), (32, mid)], style))?,
            Stroke::Dashed => {
                for x in [4, 17] {
                    area.draw(&PathElement::new(vec![(x, mid), (x + 9, mid)], style))?;
                }
            }
            Stroke::Dotted => {
                for x in (5..32).step_by(6) {
                    area.draw(&Circle::new((x, mid), 1, e.color.filled()))?;
                }
            }
            Stroke::None => {}
        }
        with_marker_shape!(e.marker, e.color, |shape| area.draw(&shape((18, mid))))?;
        for line in wrap(e.text, chars) {
            area.draw(&Text::new(line, (SAMPLE, y), font.clone()))?;
            y += LINE;
        }
        y += 3;
    }
    let grey = font.color(&COLORS[7]);
    y += 6;
    for note in notes {
        for line in wrap(note, chars + SAMPLE as usize / 7) {
            area.draw(&Text::new(line, (4, y), grey.clone()))?;
            y += LINE;
        }
        y += 3;
    }
    Ok(())
}
