//! A recording of a real robot: per sample, each actuator's displacement (mm) and a measured
//! point (mm, in the measurement system's frame), read from CSV with the user's mapping of
//! columns to tendon labels.

use super::CalibrationError;

/// One actuator column and the tendon it drives: `column=label`, or `-column=label` where the
/// hardware counts a pull negative.
///
/// ```
/// let m = planners::calibration::ColumnMap::parse_list("servo_4_mm=l1.1,-servo_3_mm=l1.2").unwrap();
/// assert_eq!((m[1].column.as_str(), m[1].tendon.as_str(), m[1].sign), ("servo_3_mm", "l1.2", -1.0));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnMap {
    /// The CSV column.
    pub column: String,
    /// The tendon's label (`l<section>.<tendon>`).
    pub tendon: String,
    /// `1` or `-1`: the column's value times this is the pull (mm, pull positive).
    pub sign: f64,
}

impl ColumnMap {
    /// Parses `column=label` pairs separated by commas, each column optionally prefixed by `-`.
    ///
    /// ```
    /// assert!(planners::calibration::ColumnMap::parse_list("servo_4_mm").is_err());
    /// ```
    pub fn parse_list(text: &str) -> Result<Vec<Self>, CalibrationError> {
        text.split(',')
            .map(|item| {
                let (column, tendon) = item.split_once('=').ok_or_else(|| {
                    CalibrationError::Input(format!(
                        "--columns: {item:?} has no `=`: map each actuator column to a tendon label (servo_4_mm=l1.1, or -servo_4_mm=l1.1 for a negative pull)"
                    ))
                })?;
                let column = column.trim();
                let (sign, column) = match column.strip_prefix('-') {
                    Some(c) => (-1.0, c),
                    None => (1.0, column),
                };
                Ok(Self { column: column.to_owned(), tendon: tendon.trim().to_owned(), sign })
            })
            .collect()
    }
}

/// The samples of a recording, in the robot's tendon order.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// Per sample: every tendon's pull (mm, pull positive; 0 for tendons no column drives).
    pub displacements: Vec<Vec<f64>>,
    /// Per sample: the measured point (mm).
    pub measured: Vec<[f64; 3]>,
    /// Per sample: the `pattern_label` column where there is one.
    pub patterns: Vec<String>,
}

impl Recording {
    /// Reads CSV `text` (a header row, then one row per sample) with `columns` mapped to the
    /// robot's `tendons` (its labels, in order) and the three `measured` columns.
    ///
    /// ```
    /// use planners::calibration::{ColumnMap, Recording};
    /// let csv = "a,b,x,y,z\n1,2,0,0,100\n-1,0,1,2,99\n";
    /// let map = ColumnMap::parse_list("a=l1.1,-b=l1.2").unwrap();
    /// let tendons = ["l1.1", "l1.2", "l1.3"].map(String::from);
    /// let r = Recording::from_csv(csv, &map, ["x", "y", "z"], &tendons).unwrap();
    /// assert_eq!(r.displacements[0], [1.0, -2.0, 0.0]);
    /// assert_eq!(r.measured[1], [1.0, 2.0, 99.0]);
    /// assert!(Recording::from_csv(csv, &map, ["x", "y", "w"], &tendons).unwrap_err().to_string().contains("`w`"));
    /// ```
    pub fn from_csv(
        text: &str,
        columns: &[ColumnMap],
        measured: [&str; 3],
        tendons: &[String],
    ) -> Result<Self, CalibrationError> {
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or_else(|| CalibrationError::Input("the recording is empty".to_owned()))?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let find = |name: &str| {
            names.iter().position(|n| *n == name).ok_or_else(|| {
                CalibrationError::Input(format!("the recording has no column `{name}`; it has {}", names.join(", ")))
            })
        };
        let mut actuators = Vec::with_capacity(columns.len());
        for map in columns {
            let tendon = tendons.iter().position(|t| *t == map.tendon).ok_or_else(|| {
                CalibrationError::Input(format!(
                    "--columns: the robot has no tendon `{}`; its tendons are {}",
                    map.tendon,
                    tendons.join(", ")
                ))
            })?;
            if actuators.iter().any(|(_, t, _)| *t == tendon) {
                return Err(CalibrationError::Input(format!("--columns: tendon `{}` is mapped twice", map.tendon)));
            }
            actuators.push((find(&map.column)?, tendon, map.sign));
        }
        let point: Vec<usize> = measured.iter().map(|m| find(m)).collect::<Result<_, _>>()?;
        let pattern = names.iter().position(|n| *n == "pattern_label");
        let mut recording = Self { displacements: Vec::new(), measured: Vec::new(), patterns: Vec::new() };
        for (line, row) in lines {
            let cells: Vec<&str> = row.split(',').collect();
            let number = |c: usize| -> Result<f64, CalibrationError> {
                let cell = cells.get(c).map_or("", |s| s.trim());
                match cell.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(CalibrationError::Input(format!(
                        "line {}: column `{}` is {cell:?}, not a finite number",
                        line + 1,
                        names[c]
                    ))),
                }
            };
            let mut d = vec![0.0; tendons.len()];
            for &(c, tendon, sign) in &actuators {
                d[tendon] = sign * number(c)?;
            }
            recording.displacements.push(d);
            recording.measured.push([number(point[0])?, number(point[1])?, number(point[2])?]);
            recording.patterns.push(pattern.and_then(|p| cells.get(p)).map_or(String::new(), |s| s.trim().to_owned()));
        }
        Ok(recording)
    }

    /// The number of samples.
    ///
    /// ```
    /// let r = planners::calibration::Recording { displacements: vec![], measured: vec![], patterns: vec![] };
    /// assert_eq!(r.len(), 0);
    /// ```
    #[must_use]
    pub fn len(&self) -> usize {
        self.measured.len()
    }

    /// `true` without samples.
    ///
    /// ```
    /// let r = planners::calibration::Recording { displacements: vec![], measured: vec![], patterns: vec![] };
    /// assert!(r.is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.measured.is_empty()
    }
}
