//! The kinematics of one configuration: the pose, the Jacobians of DQ Robotics, backbone
//! frames and points, and the tendons, each as float64 arrays (mm, rad).

use cc_robot::{Jacobians, Kinematics};
use numpy::{PyArray1, PyArray2, ToPyArray};
use pyo3::prelude::*;

use crate::arrays::{array1, array2, finite, fixed, vector};
use crate::dq::Dq;
use crate::errors::{Failure, Outcome};
use crate::robot::Robot;

type Matrix<'py> = Bound<'py, PyArray2<f64>>;
type Vector<'py> = Bound<'py, PyArray1<f64>>;

#[pymethods]
impl Robot {
    /// The tip pose at ``q`` as a unit dual quaternion (DQ Robotics' ``fkm``); with
    /// ``to_ith_link``, the frame after that link (from 0, counting joints and sections in
    /// their order: DQ Robotics' ``fkm(q, i)``, without the tool also for the last).
    #[pyo3(signature = (q, to_ith_link = None))]
    fn fkm(&self, q: &Bound<'_, PyAny>, to_ith_link: Option<i64>) -> Outcome<Dq> {
        let q = self.configuration(q)?;
        let Some(i) = to_ith_link else {
            return Ok(Dq(self.chain.pose(&q)?));
        };
        let frames = self.chain.link_frames(&q)?;
        let frame = usize::try_from(i).ok().and_then(|i| frames.get(i)).ok_or_else(|| {
            Failure::input(
                "to_ith_link",
                format!("must be a link from 0 to {} (joints and sections), got {i}", frames.len() as i64 - 1),
            )
        })?;
        Ok(Dq(frame.pose))
    }

    /// The frame after every joint and every section, in the order of the links: their
    /// names (a joint's coordinate label, or ``"section K"`` from 1) and their poses as
    /// ``vec8`` rows, shape (m, 8).
    fn link_frames<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<(Vec<String>, Matrix<'py>)> {
        let frames = self.chain.link_frames(&self.configuration(q)?)?;
        let space = self.chain.space();
        let labels = space.labels();
        let names = frames
            .iter()
            .map(|f| match f.kind {
                cc_robot::LinkKind::Joint(j) => {
                    space.joints().get(j).and_then(|(c, _)| labels.get(*c)).cloned().unwrap_or_default()
                }
                cc_robot::LinkKind::Section(k) => format!("section {}", k + 1),
            })
            .collect();
        let poses: Vec<[f64; 8]> = frames.iter().map(|f| f.pose.to_array()).collect();
        Ok((names, array2(py, &poses)))
    }

    /// The tip position at ``q`` (mm), shape (3,).
    fn position<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Vector<'py>> {
        Ok(array1(py, &self.chain.position(&self.configuration(q)?)?))
    }

    /// The 8 x n Jacobian of the pose's eight numbers ``vec8(fkm(q))`` (DQ Robotics'
    /// ``pose_jacobian``), exact.
    fn pose_jacobian<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Matrix<'py>> {
        Ok(self.chain.pose_jacobian(&self.configuration(q)?)?.1.to_pyarray(py))
    }

    /// The 6 x n geometric Jacobian ``[J_v; J_w]`` (mm and rad per coordinate unit; the
    /// tip's linear and angular velocity in the base frame), exact.
    fn geometric_jacobian<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Matrix<'py>> {
        Ok(self.chain.geometric_jacobian(&self.configuration(q)?)?.to_pyarray(py))
    }

    /// The 4 x n Jacobian of the translation as a pure quaternion ``(0, x, y, z)`` (DQ
    /// Robotics' ``translation_jacobian``; its first row is 0).
    fn translation_jacobian<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Matrix<'py>> {
        Ok(self.chain.translation_jacobian(&self.configuration(q)?)?.to_pyarray(py))
    }

    /// The 4 x n Jacobian of the rotation quaternion (DQ Robotics' ``rotation_jacobian``).
    fn rotation_jacobian<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Matrix<'py>> {
        Ok(self.chain.rotation_jacobian(&self.configuration(q)?)?.to_pyarray(py))
    }

    /// The 8 x n Jacobian of the tool's line along ``axis`` (in the tip frame; default its
    /// z axis) as a Pluecker dual quaternion (DQ Robotics' ``line_jacobian``).
    #[pyo3(signature = (q, axis = None))]
    fn line_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        axis: Option<&Bound<'py, PyAny>>,
    ) -> Outcome<Matrix<'py>> {
        let axis = axis.map(|a| fixed::<3>(a, "axis")).transpose()?.unwrap_or([0.0, 0.0, 1.0]);
        Ok(self.chain.line_jacobian(&self.configuration(q)?, axis)?.1.to_pyarray(py))
    }

    /// The squared distance (mm^2) from the tip to ``point`` and its Jacobian, shape (n,)
    /// (DQ Robotics' ``point_to_point_distance_jacobian``, also of the squared distance).
    fn distance_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        point: &Bound<'py, PyAny>,
    ) -> Outcome<(f64, Vector<'py>)> {
        let point = fixed::<3>(point, "point")?;
        let (d2, j) = self.chain.distance_jacobian(&self.configuration(q)?, point)?;
        Ok((d2, array1(py, j.as_slice())))
    }

    /// The time derivative of the pose Jacobian along the rates ``qd`` (8 x n; DQ Robotics'
    /// ``pose_jacobian_derivative``), exact.
    fn pose_jacobian_derivative<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> Outcome<Matrix<'py>> {
        let (q, qd) = (self.configuration(q)?, self.sized(qd, "qd")?);
        Ok(self.chain.pose_jacobian_derivative(&q, &qd)?.to_pyarray(py))
    }

    /// Frames along the backbone: ``points`` evenly spaced per section, both ends included,
    /// base first. Returns ``(section, s, poses)``: the section of each frame (from 0,
    /// shape (m,)), its arc fraction in [0, 1] (m,), and its pose as ``vec8`` rows (m, 8).
    fn frames<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        points: i64,
    ) -> Outcome<(Vec<usize>, Vector<'py>, Matrix<'py>)> {
        let points = usize::try_from(points)
            .map_err(|_| Failure::input("points", format!("must be a count of frames per section, got {points}")))?;
        let frames = self.chain.backbone_frames(&self.configuration(q)?, points)?;
        let sections = frames.iter().map(|f| f.section).collect();
        let s: Vec<f64> = frames.iter().map(|f| f.s).collect();
        let poses: Vec<[f64; 8]> = frames.iter().map(|f| f.pose.to_array()).collect();
        Ok((sections, array1(py, &s), array2(py, &poses)))
    }

    /// The position (mm, shape (3,)) of the backbone point at arc fraction ``s`` of section
    /// ``section`` (from 0) and its 3 x n Jacobian.
    fn point_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        section: i64,
        s: f64,
    ) -> Outcome<(Vector<'py>, Matrix<'py>)> {
        finite(&[s], "s")?;
        let count = self.chain.section_count();
        let section = usize::try_from(section).map_err(|_| {
            Failure::input("section", format!("must be a section from 0 to {}, got {section}", count as i64 - 1))
        })?;
        let (p, j) = self.chain.point_jacobian(&self.configuration(q)?, section, s)?;
        Ok((array1(py, &p), j.to_pyarray(py)))
    }

    /// Every tendon's shortening (mm, positive = shorter), shape (m,), in the order of
    /// ``tendon_labels``.
    fn tendon_shortening<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Vector<'py>> {
        let groups = self.chain.tendon_shortening(&self.configuration(q)?)?;
        Ok(array1(py, &groups.concat()))
    }

    /// The tendon Jacobian ``d l / d q`` (mm per coordinate unit), shape (m, n).
    fn tendon_jacobian<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<Matrix<'py>> {
        Ok(self.chain.tendon_jacobian(&self.configuration(q)?)?.to_pyarray(py))
    }

    /// The configuration whose tendons shorten by ``shortening`` (mm, shape (m,), the order
    /// of ``tendon_labels``), by least squares, and the residual (mm; 0 for consistent
    /// input). ``q`` has every coordinate; joints and twists, which the tendons do not
    /// determine, read their straight value (0, or a joint's limit nearer 0).
    #[pyo3(name = "from_shortening")]
    fn configuration_from_shortening<'py>(
        &self,
        py: Python<'py>,
        shortening: &Bound<'py, PyAny>,
    ) -> Outcome<(Vector<'py>, f64)> {
        let flat = vector(shortening, "shortening")?;
        let rows = self.chain.space().tendon_rows();
        if flat.len() != rows.len() {
            return Err(Failure::shape(
                "shortening",
                format!(
                    "expected one value per tendon ({}: {}), got {}",
                    rows.len(),
                    self.tendon_labels().join(", "),
                    flat.len()
                ),
            ));
        }
        let mut groups = vec![Vec::new(); self.chain.section_count()];
        for (row, value) in rows.iter().zip(flat) {
            groups[row.section].push(value);
        }
        let solution = self.chain.configuration_from_tendons(&groups)?;
        Ok((array1(py, &solution.q), solution.residual))
    }
}

#[pymethods]
impl Robot {
    /// The backbone point of ``q`` nearest to an obstacle of ``scene`` (a ``Scene`` or the
    /// path of a scene file): its signed distance (mm), the obstacle and where the point is.
    fn clearance(&self, q: &Bound<'_, PyAny>, scene: &Bound<'_, PyAny>) -> Outcome<crate::scene::Nearest> {
        let q = self.configuration(q)?;
        let scene = crate::scene::scene_argument(Some(scene))?.ok_or_else(|| Failure::input("scene", "is missing"))?;
        let nearest = scene.nearest(&self.chain, &q)?;
        Ok(crate::scene::Nearest::new(nearest, scene.margin()))
    }
}
