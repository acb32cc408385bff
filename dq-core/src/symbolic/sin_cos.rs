/// `(sin(x), cos(x))` without a call: `x` reduced by `n pi/2`, with `pi/2` split into two
/// 33-bit parts and a remainder (good to 118 bits, enough near every multiple), then fdlibm's
/// polynomials of sine and cosine on `[-pi/4, pi/4]` and the quadrant `n mod 4`.
/// Within 1 ulp of the math library's `sin` and `cos`; `|x| >= 1e6`, NaN and infinities
/// are left to them.
#[inline(always)]
fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < 1.0e6 {
        // adding 1.5 * 2^52 rounds to an integer, which the low bits then hold
        let shifted = x * std::f64::consts::FRAC_2_PI + 6_755_399_441_055_744.0;
        let n = shifted - 6_755_399_441_055_744.0;
        // x - n pi/2 = y + tail; n times each part of pi/2 is exact for |n| < 2^20
        let t = x - n * 1.570_796_326_734_125_6;
        let w = n * 6.077_100_506_303_966e-11;
        let r = t - w;
        let w = n * 2.022_266_248_795_950_6e-21 - ((t - r) - w);
        let y = r - w;
        let tail = (r - y) - w;
        // the polynomials in z = y^2 by Estrin's scheme (in powers of z^2): shorter chains
        let z = y * y;
        let v = z * y;
        let zz = z * z;
        let p = (8.333_333_333_322_49e-3 + z * -1.984_126_982_985_795e-4)
            + zz * ((2.755_731_370_707_006_8e-6 + z * -2.505_076_025_340_686_3e-8) + zz * 1.589_690_995_211_55e-10);
        let sin = y - ((z * (0.5 * tail - v * p) - tail) - v * (-0.166_666_666_666_666_32));
        let p = z * ((0.041_666_666_666_666_6 + z * -0.001_388_888_888_887_411) + zz * 2.480_158_728_947_673e-5)
            + zz * zz
                * ((-2.755_731_435_139_066_3e-7 + z * 2.087_572_321_298_175e-9) + zz * (-1.135_964_755_778_819_5e-11));
        let half = 0.5 * z;
        let w = 1.0 - half;
        let cos = w + (((1.0 - w) - half) + (z * p - y * tail));
        let quadrant = shifted.to_bits() & 3;
        let (sin, cos) = if quadrant & 1 == 0 { (sin, cos) } else { (cos, -sin) };
        if quadrant & 2 == 0 { (sin, cos) } else { (-sin, -cos) }
    } else {
        (x.sin(), x.cos())
    }
}
