//! Forward dynamics and `B⁻¹` as straight-line code: an unrolled LDLᵀ
//! factorisation of the symbolic `B` (Golub & Van Loan, Alg. 4.1.2), so
//! that the scheduler shares `B`, the factors and the bias torque between
//! the outputs. Exact zeros of `B` (structurally decoupled joints) fold
//! through the factorisation.

use nalgebra::{SMatrix, SVector};
use symdyn_expr::Expr;

/// `B = L D Lᵀ`, `L` unit lower triangular: `(L, 1/D)` (the reciprocals
/// are what the solves use, so each pivot is divided once).
pub fn ldl<const N: usize>(b: &SMatrix<Expr, N, N>) -> (SMatrix<Expr, N, N>, SVector<Expr, N>) {
    let mut l = SMatrix::<Expr, N, N>::identity();
    let mut d = SVector::<Expr, N>::zeros();
    let mut d_inv = SVector::<Expr, N>::zeros();
    // w[(i, k)] = L_ik D_k, kept so each product is formed once.
    let mut w = SMatrix::<Expr, N, N>::zeros();
    for j in 0..N {
        // D_j = B_jj − Σ_{k<j} L_jk (L_jk D_k)
        let terms: Vec<Expr> = (0..j).map(|k| l[(j, k)] * w[(j, k)]).collect();
        d[j] = b[(j, j)] - Expr::sum_of(&terms);
        d_inv[j] = Expr::int(1) / d[j];
        for i in j + 1..N {
            // L_ij D_j = B_ij − Σ_{k<j} L_ik (L_jk D_k)
            let terms: Vec<Expr> = (0..j).map(|k| l[(i, k)] * w[(j, k)]).collect();
            w[(i, j)] = b[(i, j)] - Expr::sum_of(&terms);
            l[(i, j)] = w[(i, j)] * d_inv[j];
        }
    }
    (l, d_inv)
}

/// `x = L⁻ᵀ D⁻¹ L⁻¹ r`: forward substitution, scaling, back substitution.
pub fn ldl_solve<const N: usize>(
    l: &SMatrix<Expr, N, N>,
    d_inv: &SVector<Expr, N>,
    r: &SVector<Expr, N>,
) -> SVector<Expr, N> {
    let mut y = *r;
    for i in 0..N {
        let terms: Vec<Expr> = (0..i).map(|k| l[(i, k)] * y[k]).collect();
        y[i] = r[i] - Expr::sum_of(&terms);
    }
    let mut x = y.component_mul(d_inv);
    for i in (0..N).rev() {
        let terms: Vec<Expr> = (i + 1..N).map(|k| l[(k, i)] * x[k]).collect();
        x[i] -= Expr::sum_of(&terms);
    }
    x
}

/// `B⁻¹ = L⁻ᵀ D⁻¹ L⁻¹`: with `X = L⁻¹` (unit lower triangular),
/// `(B⁻¹)_ij = Σ_{k ≥ max(i, j)} X_ki X_kj / D_k`, symmetric.
pub fn ldl_inverse<const N: usize>(
    l: &SMatrix<Expr, N, N>,
    d_inv: &SVector<Expr, N>,
) -> SMatrix<Expr, N, N> {
    let mut x = SMatrix::<Expr, N, N>::identity();
    for j in 0..N {
        for i in j + 1..N {
            // Row i of L X = I below the diagonal: X_ij = −Σ_{j≤k<i} L_ik X_kj.
            let terms: Vec<Expr> = (j..i).map(|k| l[(i, k)] * x[(k, j)]).collect();
            x[(i, j)] = -Expr::sum_of(&terms);
        }
    }
    let mut inverse = SMatrix::<Expr, N, N>::zeros();
    for i in 0..N {
        for j in i..N {
            let terms: Vec<Expr> = (j..N).map(|k| x[(k, i)] * x[(k, j)] * d_inv[k]).collect();
            inverse[(i, j)] = Expr::sum_of(&terms);
            inverse[(j, i)] = inverse[(i, j)];
        }
    }
    inverse
}

/// The forward dynamics of `B q̈ + n = u` and `B⁻¹`.
pub(super) struct Forward<const N: usize> {
    pub qdd: SVector<Expr, N>,
    pub inverse: SMatrix<Expr, N, N>,
}

/// `q̈ = B⁻¹ (u − n)` and `B⁻¹`, sharing one factorisation of `B`.
///
/// The factorisation runs from the last joint to the first (`LDLᵀ` of
/// `P B P`, `P` the reversal, Featherstone's `LᵀDL` order): the CRBA
/// finishes `B`'s last row first and `B₁₁`, the whole arm's composite,
/// last, so that each pivot's division starts while the rest of `B` is
/// still being computed instead of a chain of `N` divisions after it.
pub(super) fn forward<const N: usize>(
    b: &SMatrix<Expr, N, N>,
    n: &SVector<Expr, N>,
    u: &SVector<Expr, N>,
) -> Forward<N> {
    let reversed = |m: &SMatrix<Expr, N, N>| SMatrix::from_fn(|i, j| m[(N - 1 - i, N - 1 - j)]);
    let flip = |v: &SVector<Expr, N>| SVector::from_fn(|i, _| v[N - 1 - i]);
    let (l, d_inv) = ldl(&reversed(b));
    Forward {
        qdd: flip(&ldl_solve(&l, &d_inv, &flip(&(u - n)))),
        inverse: reversed(&ldl_inverse(&l, &d_inv)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_expr::{Env, eval_many};

    /// A symmetric positive-definite matrix of symbols and a right-hand side:
    /// the solve and the inverse evaluated equal nalgebra's Cholesky.
    #[test]
    fn ldl_solves_and_inverts_like_cholesky() {
        symdyn_expr::reset();
        let b =
            SMatrix::<Expr, 3, 3>::from_fn(|i, j| Expr::sym(&format!("b{}{}", i.min(j), i.max(j))));
        let r = SVector::<Expr, 3>::from_fn(|i, _| Expr::sym(&format!("r{i}")));
        let values = nalgebra::Matrix3::new(4.0, 1.0, -0.5, 1.0, 3.0, 0.25, -0.5, 0.25, 2.0);
        let rhs = nalgebra::Vector3::new(1.0, -2.0, 0.5);
        let mut env = Env::new();
        for i in 0..3 {
            env.set(&format!("r{i}"), rhs[i]);
            for j in i..3 {
                env.set(&format!("b{i}{j}"), values[(i, j)]);
            }
        }
        let chol = values.cholesky().unwrap();
        let (x_ref, inv_ref) = (chol.solve(&rhs), chol.inverse());
        let (l, d_inv) = ldl(&b);
        // Tip-first, as the derivation runs it: `B q̈ + n = u` with n = 0.
        let tip_first = forward(&b, &SVector::zeros(), &r);
        for (x, inverse) in [
            (ldl_solve(&l, &d_inv, &r), ldl_inverse(&l, &d_inv)),
            (tip_first.qdd, tip_first.inverse),
        ] {
            let x = eval_many(x.as_slice(), &env).unwrap();
            let inverse = eval_many(inverse.as_slice(), &env).unwrap();
            for (a, e) in x
                .iter()
                .zip(x_ref.iter())
                .chain(inverse.iter().zip(inv_ref.iter()))
            {
                assert!((a - e).abs() < 1e-13, "{a} vs {e}");
            }
        }
    }
}
