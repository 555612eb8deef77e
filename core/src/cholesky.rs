//! The inverse of a symmetric positive-definite matrix by its Cholesky
//! factor, `B = L Lᵀ`, `B⁻¹ = L⁻ᵀ L⁻¹` (Golub & Van Loan §4.2), in place
//! on fixed-size arrays: three triangular sweeps of `N³/6` multiplications
//! each, about a third of solving `B X = 1` column by column.

use nalgebra::SMatrix;

/// `B⁻¹` for a symmetric positive-definite `B` (only its lower triangle is
/// read); `None` when a pivot is not positive (not positive definite, or
/// not finite).
pub fn spd_inverse<const N: usize>(b: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    // L, with the reciprocals of its diagonal kept apart (no division below).
    let mut l = [[0.0; N]; N];
    let mut inv_diag = [0.0; N];
    for j in 0..N {
        let pivot = b[(j, j)] - dot(&l[j][..j], &l[j][..j]);
        if !(pivot > 0.0 && pivot.is_finite()) {
            return None;
        }
        let l_jj = libm::sqrt(pivot);
        l[j][j] = l_jj;
        inv_diag[j] = 1.0 / l_jj;
        for i in j + 1..N {
            l[i][j] = (b[(i, j)] - dot(&l[i][..j], &l[j][..j])) * inv_diag[j];
        }
    }
    // W = L⁻¹ (lower triangular) by forward substitution, column by column.
    let mut w = [[0.0; N]; N];
    for j in 0..N {
        w[j][j] = inv_diag[j];
        for i in j + 1..N {
            let mut s = 0.0;
            for k in j..i {
                s += l[i][k] * w[k][j];
            }
            w[i][j] = -s * inv_diag[i];
        }
    }
    // B⁻¹ = Wᵀ W: entry (i, j) is Σ_{k ≥ max(i, j)} w_ki w_kj.
    let mut inverse = SMatrix::<f64, N, N>::zeros();
    for i in 0..N {
        for j in 0..=i {
            let mut s = 0.0;
            for row in w.iter().skip(i) {
                s += row[i] * row[j];
            }
            inverse[(i, j)] = s;
            inverse[(j, i)] = s;
        }
    }
    Some(inverse)
}

/// `aᵀ b` of two equally long slices.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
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
