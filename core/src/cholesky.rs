//! The inverse of a symmetric positive-definite matrix by its square-root-free
//! Cholesky factorisation, `B = L D Lᵀ` with `L` unit lower triangular
//! (Golub & Van Loan Alg. 4.1.2), `B⁻¹ = L⁻ᵀ D⁻¹ L⁻¹`, on fixed-size arrays:
//! three triangular sweeps of about `N³/6` multiply–adds each and `N`
//! divisions, no square roots (whose latency, in the chain of pivots, the
//! `L Lᵀ` form pays `N` times).

use nalgebra::SMatrix;

/// `B⁻¹` for a symmetric positive-definite `B` (only its lower triangle is
/// read); `None` when a pivot is not positive (not positive definite, or
/// not finite).
#[must_use]
pub fn spd_inverse<const N: usize>(b: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    // L, with w_ik = L_ik D_k kept so each product is formed once, and the
    // pivots' reciprocals (one division each).
    let mut l = [[0.0; N]; N];
    let mut w = [[0.0; N]; N];
    let mut d_inv = [0.0; N];
    for j in 0..N {
        // D_j = B_jj − Σ_{k<j} L_jk (L_jk D_k)
        let mut pivot = b[(j, j)];
        for k in 0..j {
            pivot -= l[j][k] * w[j][k];
        }
        if !(pivot > 0.0 && pivot.is_finite()) {
            return None;
        }
        d_inv[j] = 1.0 / pivot;
        for i in j + 1..N {
            // L_ij D_j = B_ij − Σ_{k<j} L_ik (L_jk D_k)
            let mut s = b[(i, j)];
            for k in 0..j {
                s -= l[i][k] * w[j][k];
            }
            w[i][j] = s;
            l[i][j] = s * d_inv[j];
        }
    }
    // X = L⁻¹ (unit lower triangular): X_ij = −Σ_{j≤k<i} L_ik X_kj. Indexed
    // loops: an iterator over X's rows measured twice as slow here.
    let mut x = [[0.0; N]; N];
    #[allow(clippy::needless_range_loop)]
    for j in 0..N {
        x[j][j] = 1.0;
        for i in j + 1..N {
            let mut s = 0.0;
            for k in j..i {
                s += l[i][k] * x[k][j];
            }
            x[i][j] = -s;
        }
    }
    // B⁻¹ = Xᵀ D⁻¹ X: entry (i, j), i ≥ j, is Σ_{k ≥ i} X_ki (X_kj / D_k).
    let mut scaled = [[0.0; N]; N];
    for k in 0..N {
        for j in 0..=k {
            scaled[k][j] = x[k][j] * d_inv[k];
        }
    }
    let mut inverse = SMatrix::<f64, N, N>::zeros();
    for i in 0..N {
        for j in 0..=i {
            let mut s = 0.0;
            for k in i..N {
                s += x[k][i] * scaled[k][j];
            }
            inverse[(i, j)] = s;
            inverse[(j, i)] = s;
        }
    }
    Some(inverse)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// `B B⁻¹ = 1` for an SPD `B = A Aᵀ + 1` of an arbitrary `A`, and the same
    /// inverse as nalgebra's LU.
    #[test]
    fn inverts_a_positive_definite_matrix() {
        let a = SMatrix::<f64, 5, 5>::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 / 3.0 - 1.5);
        let b = a * a.transpose() + SMatrix::identity();
        let inverse = spd_inverse(&b).unwrap();
        assert!((b * inverse - SMatrix::<f64, 5, 5>::identity()).amax() < 1e-12);
        assert!((inverse - b.try_inverse().unwrap()).amax() < 1e-12);
    }

    /// An indefinite or non-finite matrix has no positive pivots.
    #[test]
    fn rejects_what_is_not_positive_definite() {
        let indefinite = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 1.0);
        assert!(spd_inverse(&indefinite).is_none());
        let nan = SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 1.0);
        assert!(spd_inverse(&nan).is_none());
    }
}
