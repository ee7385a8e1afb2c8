//! Powers that give the same bits on every platform.
//!
//! Repeated squaring for whole exponents (the common alpha = 1, beta = 7), the pure-Rust
//! `libm` otherwise, never the system library's `powf`.

/// `base^exp` for `base >= 0`.
#[inline]
pub fn pow(base: f64, exp: f64) -> f64 {
    if exp == exp.trunc() && exp.abs() <= 64.0 {
        let mut n = exp.abs() as u32;
        let mut b = base;
        let mut acc = 1.0;
        while n > 0 {
            if n & 1 == 1 {
                acc *= b;
            }
            b *= b;
            n >>= 1;
        }
        if exp < 0.0 {
            1.0 / acc
        } else {
            acc
        }
    } else {
        libm::pow(base, exp)
    }
}

#[cfg(test)]
mod tests {
    use super::pow;

    #[test]
    fn matches_powf_closely() {
        for &b in &[0.0, 0.5, 1.0, 2.0, 3.7, 1e-3] {
            for &e in &[0.0, 1.0, 2.0, 7.0, 0.5, 1.5, 2.25] {
                let want = f64::powf(b, e);
                let got = pow(b, e);
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{b}^{e}: {got} vs {want}"
                );
            }
        }
        assert_eq!(pow(2.0, -2.0), 0.25);
    }
}
