//! The dual-quaternion product against nalgebra's `DualQuaternion` product and a `Matrix4`
//! product (the cost model of the DH baseline).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dq_core::{DualQuaternion, Quaternion};

fn products(c: &mut Criterion) {
    let a =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([0.0, 0.6, 0.8], 0.7), [1.0, 2.0, 3.0]);
    let b =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([1.0, 0.0, 0.0], -0.4), [0.0, 5.0, 1.0]);
    let (na, nb) = (*a.to_nalgebra().as_ref(), *b.to_nalgebra().as_ref());
    let (ma, mb) = (a.to_matrix4(), b.to_matrix4());
    let mut g = c.benchmark_group("product");
    g.bench_function("dq-core", |bench| bench.iter(|| black_box(black_box(a) * black_box(b))));
    g.bench_function("nalgebra-dual-quaternion", |bench| bench.iter(|| black_box(black_box(na) * black_box(nb))));
    g.bench_function("nalgebra-matrix4", |bench| bench.iter(|| black_box(black_box(ma) * black_box(mb))));
    g.finish();
}

criterion_group!(benches, products);
criterion_main!(benches);
