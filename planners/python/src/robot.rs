//! `continuum_dq.Robot`: a robot from its description (TOML, a file or a preset), with its
//! coordinates and limits; it pickles as its description.

use std::path::PathBuf;

use cc_robot::{Chain, Coordinates, Kinematics, presets};
use numpy::PyArray1;
use numpy::PyArray2;
use pyo3::prelude::*;

use crate::arrays::{array1, array2, vector};
use crate::errors::{Failure, Outcome};

/// A continuum robot (sections, rigid joints, offsets and a tool in one chain), exact in
/// every configuration. Lengths in mm, angles in rad.
#[pyclass(frozen, module = "continuum_dq", name = "Robot")]
#[derive(Debug, Clone)]
pub struct Robot {
    pub chain: Chain,
}

impl Robot {
    /// `q` as the robot's configuration: its length and finiteness checked.
    pub fn configuration(&self, q: &Bound<'_, PyAny>) -> Outcome<Vec<f64>> {
        self.sized(q, "q")
    }

    /// A vector of one value per coordinate (`q`, `qd`).
    pub fn sized(&self, value: &Bound<'_, PyAny>, what: &str) -> Outcome<Vec<f64>> {
        let v = vector(value, what)?;
        if v.len() != self.chain.dof() {
            return Err(Failure::shape(what, format!("expected {} coordinates, got {}", self.chain.dof(), v.len())));
        }
        Ok(v)
    }
}

#[pymethods]
impl Robot {
    /// A robot from a TOML robot file (the format of ``cc-robot/robots/*.toml``).
    #[staticmethod]
    fn from_file(path: PathBuf) -> Outcome<Self> {
        Ok(Self { chain: Chain::from_file(path)? })
    }

    /// A robot of the rigid joints of a URDF file, from ``base_link`` (the tree's root when
    /// ``None``) to ``tip_link``: revolute, continuous, prismatic and fixed joints, lengths
    /// converted from metres to mm. Errors (``DescriptionError``) name the element's line.
    #[staticmethod]
    #[pyo3(signature = (path, tip_link, base_link = None))]
    fn from_urdf(path: PathBuf, tip_link: &str, base_link: Option<&str>) -> Outcome<Self> {
        Ok(Self { chain: Chain::from_urdf(path, base_link, tip_link)? })
    }

    /// A robot from the text of a TOML robot file.
    #[staticmethod]
    fn from_toml(text: &str) -> Outcome<Self> {
        Ok(Self { chain: Chain::from_toml(text)? })
    }

    /// A built-in robot by name: ``paper``, ``paper_through``, ``peer``, ``lwr4``, ``panda``,
    /// ``catheter``, ``lwr4_tdcr`` (also in ``continuum_dq.presets``).
    #[staticmethod]
    fn preset(name: &str) -> Outcome<Self> {
        presets::by_name(name).map(|chain| Self { chain }).ok_or_else(|| {
            Failure::input(
                "preset",
                format!("{name:?} is not a built-in robot; they are {}", presets::NAMES.join(", ")),
            )
        })
    }

    /// The same robot with every section in ``"phi_delta"`` (bending angle and plane) or
    /// ``"uv"`` (the bending vector, free of singularities) coordinates.
    fn with_coordinates(&self, coordinates: &str) -> Outcome<Self> {
        let c = match coordinates {
            "phi-delta" | "phi_delta" => Coordinates::PhiDelta,
            "uv" => Coordinates::BendingVector,
            other => return Err(Failure::unknown("coordinates", other, "\"phi_delta\" or \"uv\"")),
        };
        Ok(Self { chain: self.chain.with_coordinates(c) })
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.chain.name().to_owned()
    }

    /// The number of coordinates ``n``.
    #[getter]
    fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// The coordinates' labels (``phi1``, ``delta1``, ...), in order.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.chain.space().labels().to_vec()
    }

    /// The unit of each coordinate: ``"rad"``, or ``"mm"`` for lengths.
    #[getter]
    fn units(&self) -> Vec<&'static str> {
        self.chain.space().kinds().iter().map(|k| k.role.unit()).collect()
    }

    /// The box limits ``[min, max]`` of every coordinate, shape (n, 2) (bending cones and
    /// tendon travel are checked by ``check_limits`` too).
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        array2(py, self.chain.space().limits())
    }

    /// The tendons' labels ``l<section>.<tendon>``: the order of ``tendon_shortening``.
    #[getter]
    pub(crate) fn tendon_labels(&self) -> Vec<String> {
        self.chain.space().tendon_rows().iter().map(|r| r.label()).collect()
    }

    /// The number of sections.
    #[getter]
    fn section_count(&self) -> usize {
        self.chain.section_count()
    }

    /// The straight configuration (every section straight, joints at 0), shape (n,).
    fn straight<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.chain.straight_configuration())
    }

    /// Raises ``LimitError`` (naming the coordinate, its value and the range) unless ``q``
    /// is inside every limit: boxes, bending cones, tendon travel.
    fn check_limits(&self, q: &Bound<'_, PyAny>) -> Outcome<()> {
        let q = self.configuration(q)?;
        Ok(self.chain.check_limits(&q)?)
    }

    /// Whether ``q`` is inside every limit.
    fn within_limits(&self, q: &Bound<'_, PyAny>) -> Outcome<bool> {
        let q = self.configuration(q)?;
        Ok(self.chain.space().within_limits(&q))
    }

    /// The robot's description as the text of a TOML robot file (``from_toml`` reads it back).
    fn to_toml(&self) -> String {
        self.chain.to_toml()
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((py.get_type::<Self>().getattr("from_toml")?, (self.chain.to_toml(),)))
    }

    /// The same robot: the same base, links (names of coordinates and sections included) and
    /// tool; the robot's own name is a label and is not compared.
    fn __eq__(&self, other: &Self) -> bool {
        self.chain == other.chain
    }

    fn __repr__(&self) -> String {
        format!("Robot({:?}, dof={}, labels={:?})", self.chain.name(), self.chain.dof(), self.chain.space().labels())
    }
}
