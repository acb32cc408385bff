//! The integration's schedule: where along the backbone the RK4 steps stop for a disk, a
//! station, a point load or a section's end.
//!
//! Between two disks the rod takes `steps_per_disk` equal steps; a station or a point load
//! between them splits that interval at its arc length, each part taking as many equal steps
//! as keep them no longer than the disk interval's (so a robot with no stations and no point
//! loads is integrated exactly as before, and a load's jump falls exactly on its point).

use super::rod::{Event, Piece, Segment};

/// An event at an arc length (mm from the start of the first section).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Mark {
    pub s: f64,
    pub event: Event,
}

/// The pieces for `segments` with `marks` (stations and point loads, any order) and
/// `steps_per_disk` steps between disks. A mark at a section's end that is a point load is
/// placed after that end's jump (the load acts on the next section's first cross-section);
/// a point load at the very tip is not a mark (the caller adds it to the tip load), nor is
/// one at `s = 0` (the clamp carries it).
pub(crate) fn schedule(segments: &[Segment], marks: &[Mark], steps_per_disk: usize) -> Vec<Piece> {
    let steps_per_disk = steps_per_disk.max(1);
    let mut sorted: Vec<Mark> = marks.to_vec();
    // along the arc; at one arc length, stations before point loads (a station sees the
    // backbone before the load's jump, which only changes the strains)
    sorted.sort_by(|a, b| a.s.total_cmp(&b.s).then(is_point(a).cmp(&is_point(b))));
    let mut pieces = Vec::new();
    let mut start = 0.0;
    let mut next_mark = 0;
    for (j, seg) in segments.iter().enumerate() {
        let last = j + 1 == segments.len();
        let disk_gap = seg.length / seg.disks as f64;
        let h_max = disk_gap / steps_per_disk as f64;
        let mut at = 0.0; // offset in the segment of the last stop
        for k in 1..=seg.disks {
            let disk = seg.length * k as f64 / seg.disks as f64;
            let at_end = k == seg.disks;
            // marks strictly before this disk
            while let Some(m) = sorted.get(next_mark).filter(|m| m.s - start < disk) {
                pieces.push(piece(j, m.s - start - at, h_max, m.event));
                at = m.s - start;
                next_mark += 1;
            }
            // a whole disk interval takes steps_per_disk steps (steps_for's slack absorbs the
            // rounding of the disks' arc lengths)
            pieces.push(piece(j, disk - at, h_max, Event::Disk));
            at = disk;
            // marks exactly at this disk, after it; a point load at an inner section's end
            // waits for the jump
            while let Some(m) = sorted.get(next_mark).filter(|m| m.s - start <= disk) {
                if at_end && !last && matches!(m.event, Event::Point(_)) {
                    break;
                }
                pieces.push(Piece { segment: j, steps: 0, h: 0.0, event: m.event });
                next_mark += 1;
            }
        }
        if !last {
            pieces.push(Piece { segment: j, steps: 0, h: 0.0, event: Event::SectionEnd });
            // point loads exactly at this end act after the jump, on the next section
            while let Some(m) = sorted.get(next_mark) {
                if m.s - start > seg.length {
                    break;
                }
                pieces.push(Piece { segment: j + 1, steps: 0, h: 0.0, event: m.event });
                next_mark += 1;
            }
        }
        start += seg.length;
    }
    // marks that rounding put past the tip: at the tip
    for m in &sorted[next_mark..] {
        pieces.push(Piece { segment: segments.len() - 1, steps: 0, h: 0.0, event: m.event });
    }
    pieces
}

fn is_point(m: &Mark) -> bool {
    matches!(m.event, Event::Point(_))
}

/// The fewest equal steps no longer than `h_max` (with a relative slack of 1e-12) over `gap`.
fn steps_for(gap: f64, h_max: f64) -> usize {
    if gap <= 0.0 {
        return 0;
    }
    // the saturating cast: a gap is at most a segment, h_max at least its 1e-8 (validation)
    ((gap / h_max) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

fn piece(segment: usize, gap: f64, h_max: f64, event: Event) -> Piece {
    let steps = steps_for(gap, h_max);
    Piece { segment, steps, h: if steps == 0 { 0.0 } else { gap / steps as f64 }, event }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn segment(length: f64, disks: usize) -> Segment {
        Segment { length, disks, kse: [1.0; 3], kbt: [1.0; 3], first_tendon: 0, end_tendon: 0 }
    }

    fn total(pieces: &[Piece]) -> f64 {
        pieces.iter().map(|p| p.h * p.steps as f64).sum()
    }

    #[test]
    fn without_marks_every_disk_interval_takes_its_steps() {
        let segs = [segment(200.0, 10), segment(200.0, 10)];
        let p = schedule(&segs, &[], 2);
        assert_eq!(p.len(), 21); // 20 disks and one section end
        assert!(p.iter().filter(|p| p.event == Event::Disk).all(|p| p.steps == 2 && p.h == 10.0));
        assert_eq!(p[10].event, Event::SectionEnd);
        assert!((total(&p) - 400.0).abs() < 1e-12);
    }

    #[test]
    fn marks_split_intervals_and_keep_the_order_along_the_arc() {
        let segs = [segment(200.0, 10), segment(200.0, 10)];
        let marks = [
            Mark { s: 205.0, event: Event::Point(0) },
            Mark { s: 3.0, event: Event::Station(0) },
            Mark { s: 200.0, event: Event::Point(1) },
            Mark { s: 200.0, event: Event::Station(1) },
            Mark { s: 400.0, event: Event::Station(2) },
        ];
        let p = schedule(&segs, &marks, 2);
        assert!((total(&p) - 400.0).abs() < 1e-12);
        let events: Vec<Event> = p.iter().map(|p| p.event).filter(|e| *e != Event::Disk).collect();
        assert_eq!(
            events,
            [
                Event::Station(0),
                Event::Station(1),
                Event::SectionEnd,
                Event::Point(1),
                Event::Point(0),
                Event::Station(2)
            ]
        );
        // the station at 3 mm: one step of 3 mm, then the disk at 20 mm in two steps of 8.5
        assert_eq!((p[0].steps, p[0].h), (1, 3.0));
        assert_eq!((p[1].steps, p[1].h), (2, 8.5));
        // the load after the end belongs to the second segment
        let after = p.iter().find(|p| p.event == Event::Point(1)).unwrap();
        assert_eq!((after.segment, after.steps), (1, 0));
        let mut s = 0.0;
        for piece in &p {
            s += piece.h * piece.steps as f64;
            assert!(piece.h <= 10.0 + 1e-12);
            if piece.event == Event::Point(0) {
                assert!((s - 205.0).abs() < 1e-12);
            }
        }
    }
}
