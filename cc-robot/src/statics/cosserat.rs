//! The Cosserat rod solved by shooting: the base strains `(v0, u0)` (and the tension
//! variables of displacement-driven tendons) that make the tip's force and moment balance
//! and every driven tendon's length match, by Newton with the exact Jacobian of dual
//! integrations, a backtracking line search, and load continuation where Newton on the
//! whole load fails.

use dq_core::{DualQuaternion, Quaternion, Scalar, Vec3, vec3};
use nalgebra::DVector;

use super::continuation::{Solve, backtrack, solve_with_continuation};
use super::rod::{Event, State};
use super::shooting::Shooting;
use super::{Load, LoadFrame, Shape, Statics, StaticsError, StaticsModel, StaticsOptions, Station};

impl Statics {
    /// The shooting residual for base strains `unknowns = (v0, u0)`, generic over the scalar:
    /// the rod's body-frame force (N) and moment (N mm) at the tip, after the last tendons
    /// terminate, minus the tip load, with every tendon at its tension in `load.tensions`
    /// (displacement commands are not read here). It is zero at the solution; on duals
    /// seeded with the unknowns it carries the exact shooting Jacobian.
    ///
    /// ```
    /// use cc_robot::statics::{Load, Statics};
    /// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// // no load: the straight, unstrained rod balances exactly
    /// let r = statics.cosserat_residual(&Load::tensions(vec![0.0; 6]), [0.0, 0.0, 1.0, 0.0, 0.0, 0.0], 2);
    /// assert_eq!(r, [0.0; 6]);
    /// ```
    #[must_use]
    pub fn cosserat_residual<S: Scalar>(&self, load: &Load, unknowns: [S; 6], steps_per_disk: usize) -> [S; 6] {
        let tensions_only = Load { displacements: Vec::new(), ..load.clone() };
        let shooting = Shooting::new(self, &tensions_only, &[], steps_per_disk);
        let r = shooting.residual(&unknowns);
        std::array::from_fn(|i| r[i])
    }

    /// The Cosserat rod's shape for `load` (checked by [`solve`](Self::solve)) with
    /// `stations`. The start is the base strain of the `cc` shape where that model carries
    /// the load and converges, else of the straight rod.
    pub(super) fn cosserat(
        &self,
        load: &Load,
        options: &StaticsOptions,
        stations: &[f64],
    ) -> Result<Shape, StaticsError> {
        self.cosserat_from(load, options, stations, None).map(|(shape, _)| shape)
    }

    /// [`cosserat`](Self::cosserat) from the unknowns `start` where given (a neighbouring
    /// solution's: the base strains, then the driven tendons' tensions), and the solved
    /// unknowns.
    pub(crate) fn cosserat_from(
        &self,
        load: &Load,
        options: &StaticsOptions,
        stations: &[f64],
        start: Option<&[f64]>,
    ) -> Result<(Shape, Vec<f64>), StaticsError> {
        let unknowns = 6 + load.displacements.iter().filter(|d| d.is_some()).count();
        let start = match start.filter(|s| s.len() == unknowns) {
            Some(s) => s.to_vec(),
            None => match super::cc::check_carried(load).and_then(|()| self.constant_curvature(load, options)) {
                Ok(cc) => self.shooting_guess(load, cc.tip_position()),
                Err(_) => self.shooting_guess(load, self.straight_tip()),
            },
        };
        let rest = self.shooting_guess(&load.scaled(0.0), self.straight_tip());
        let newton = |l: &Load, x: Vec<f64>, budget: usize| {
            let shooting = Shooting::new(self, l, stations, options.steps_per_disk);
            self.newton(&shooting, x, budget, options)
        };
        let (x, iterations, residual) = solve_with_continuation(load, options, start, rest, newton).map_err(
            |(iterations, residual, reached)| StaticsError::NotConverged {
                model: "cosserat",
                iterations,
                residual,
                reached,
                tolerance: options.tolerance,
            },
        )?;
        let shooting = Shooting::new(self, load, stations, options.steps_per_disk);
        Ok((self.cosserat_shape(&shooting, stations, &x, iterations, residual), x))
    }

    /// The shape of the solved unknowns `x`.
    fn cosserat_shape(
        &self,
        shooting: &Shooting<'_>,
        arcs: &[f64],
        x: &[f64],
        iterations: usize,
        residual: f64,
    ) -> Shape {
        let mut local = Vec::new();
        let mut at_stations = Vec::new();
        let run = shooting.integrate(x, |event, s: &State<f64>| match event {
            None | Some(Event::Disk) => local.push(frame(s)),
            Some(Event::Station(i)) => at_stations.push((i, frame(s))),
            _ => {}
        });
        let gaps = run.gaps;
        let (disks, tip) = self.place(local, frame(&run.tip));
        at_stations.sort_by_key(|(i, _)| *i);
        let stations = at_stations
            .into_iter()
            .map(|(i, pose)| Station { s: arcs[i], pose: self.place_at(arcs[i], pose) })
            .collect();
        let r = self.base.rotation();
        let (kse, kbt) = (self.rod.segments[0].kse, self.rod.segments[0].kbt);
        let n0 = [kse[0] * x[0], kse[1] * x[1], kse[2] * (x[2] - 1.0)];
        let m0 = [kbt[0] * x[3], kbt[1] * x[4], kbt[2] * x[5]];
        // at the solution each driven tendon is taut (gap 0) or slack (tension 0) to the
        // tolerance: the larger of tension times the slack scale and gap says which
        let mut tensions = shooting.tensions(x);
        let mut slack = Vec::new();
        for (k, &i) in shooting.driven_tendons.iter().enumerate() {
            if gaps[k] > tensions[i] * self.slack_scale(i) {
                slack.push((i, gaps[k]));
                tensions[i] = 0.0;
            } else {
                tensions[i] = tensions[i].max(0.0);
            }
        }
        Shape {
            model: StaticsModel::Cosserat,
            disks,
            tip,
            configuration: None,
            base_force: Some(r.rotate(n0)),
            base_moment: Some(r.rotate(m0)),
            iterations,
            residual,
            tensions,
            slack,
            stations,
            cc_bending: None,
            base_strains: std::array::from_fn(|i| x[i]),
        }
    }

    /// Every tendon's path length (mm) along the Cosserat backbone for `load` (tensions
    /// given): with each tendon driven by a zero displacement and taut at its given tension,
    /// its stretched rest length less its gap.
    pub(super) fn path_lengths(&self, load: &Load, options: &StaticsOptions) -> Result<Vec<f64>, StaticsError> {
        let shape = self.solve(load, StaticsModel::Cosserat, options)?;
        let all = Load { displacements: vec![Some(0.0); self.tendons()], ..load.clone() };
        let probe = Shooting::new(self, &all, &[], options.steps_per_disk);
        let mut x = shape.base_strains.to_vec();
        x.extend(load.tensions.iter().copied());
        Ok(probe
            .integrate(&x, |_, _| {})
            .gaps
            .iter()
            .enumerate()
            .map(|(i, gap)| {
                let t = self.tendon(i);
                t.rest * (1.0 + t.compliance * load.tensions[i]) - gap - t.motor_distance
            })
            .collect())
    }

    /// The tip of the straight rod, in the local frame.
    fn straight_tip(&self) -> [f64; 3] {
        [0.0, 0.0, self.length()]
    }

    /// The start of the shooting: the base strains of a rod whose tip is at `tip` (local
    /// frame) and whose other loads act on the straight rod (the tip load, point loads,
    /// weights and distributed loads, and every tendon's pull along the backbone, balanced at
    /// the base; exact for no load but tensions), then each driven tendon's tension guess.
    fn shooting_guess(&self, load: &Load, tip: [f64; 3]) -> Vec<f64> {
        let local = |v: [f64; 3]| self.to_local(v);
        let seg = &self.rod.segments[0];
        let (force, moment) = (local(load.tip_force), local(load.tip_moment));
        let mut n = force;
        let mut m = vec3::add(moment, vec3::cross(tip, force));
        let mut start = 0.0;
        for ((length, _), w) in self.sections.iter().zip(&self.weights) {
            let f = vec3::add(
                local(load.gravity).map(|g| g * w.unwrap_or(0.0) * length),
                local(load.distributed_force).map(|f| f * length),
            );
            n = vec3::add(n, f);
            m = vec3::add(m, vec3::cross([0.0, 0.0, start + length / 2.0], f));
            m = vec3::add(m, local(load.distributed_moment).map(|l| l * length));
            start += length;
        }
        for p in &load.point_loads {
            let (f, mo) = match p.frame {
                LoadFrame::Base => (local(p.force), local(p.moment)),
                LoadFrame::Body => (p.force, p.moment),
            };
            n = vec3::add(n, f);
            m = vec3::add(m, vec3::add(mo, vec3::cross([0.0, 0.0, p.s], f)));
        }
        let mut z = Vec::new();
        for (i, (r, &given)) in self.rod.tendons.iter().zip(&load.tensions).enumerate() {
            let tau = match load.displacements.get(i) {
                Some(Some(d)) => {
                    let guess = self.tension_guess(i, *d).max(0.0);
                    z.push(guess);
                    guess
                }
                _ => given,
            };
            n[2] -= tau;
            // the tendon's pull tau e3 at r acts on the rod as the moment -(r x tau e3)
            m = vec3::add(m, [-tau * r[1], tau * r[0], 0.0]);
        }
        let mut x = vec![
            n[0] / seg.kse[0],
            n[1] / seg.kse[1],
            1.0 + n[2] / seg.kse[2],
            m[0] / seg.kbt[0],
            m[1] / seg.kbt[1],
            m[2] / seg.kbt[2],
        ];
        x.extend(z);
        x
    }

    /// Damped Newton from `x` with at most `budget` iterations.
    fn newton(&self, shooting: &Shooting<'_>, mut x: Vec<f64>, budget: usize, options: &StaticsOptions) -> Solve {
        let scale = self.force_scale(shooting.load);
        let mut best = f64::INFINITY;
        if x.len() != shooting.unknowns() {
            return Err((0, best));
        }
        for iteration in 0..=budget {
            let (value, jacobian) = if iteration == budget {
                (shooting.residual(&x), nalgebra::DMatrix::zeros(0, 0))
            } else {
                shooting.jacobian(&x)
            };
            let size = shooting.size(&value, scale);
            best = best.min(size);
            if size <= options.tolerance {
                return Ok((x, iteration, size));
            }
            if iteration == budget || !size.is_finite() {
                return Err((iteration, best));
            }
            let Some(dx) = jacobian.lu().solve(&-DVector::from_vec(value)) else {
                return Err((iteration, best));
            };
            let size_at = |trial: &[f64]| shooting.size(&shooting.residual(trial), scale);
            match backtrack(&x, dx.as_slice(), size, size_at) {
                // the trial's residual is known: a solution needs no further dual pass
                Some((trial, at)) if at <= options.tolerance => return Ok((trial, iteration + 1, at)),
                Some((trial, _)) => x = trial,
                None => return Err((iteration + 1, best)),
            }
        }
        Err((budget, best))
    }
}

/// The pose of a rod state.
pub(crate) fn frame(s: &State<f64>) -> DualQuaternion<f64> {
    let p: Vec3<f64> = [s[0], s[1], s[2]];
    DualQuaternion::from_rotation_translation(Quaternion::new(s[3], s[4], s[5], s[6]), p)
}
