//! Dispatch from a robot's run-time number of joints to the const generic
//! `N` the models and the generated code are written for.

/// The most joints a model supports: [`with_dof!`](crate::with_dof) has one
/// arm per DOF from 1 to this.
pub const MAX_DOF: usize = 12;

/// Expands `$body` with `const $n: usize` bound to `$dof` for every DOF from
/// 1 to [`MAX_DOF`]; evaluates `$other` when `$dof` is outside that range.
///
/// ```
/// use symdyn_core::with_dof;
/// let zeros = |dof: usize| with_dof!(dof, N => [0.0f64; N].len(), _ => 0);
/// assert_eq!(zeros(7), 7);
/// assert_eq!(zeros(13), 0);
/// ```
#[macro_export]
macro_rules! with_dof {
    ($dof:expr, $n:ident => $body:expr, _ => $other:expr) => {
        $crate::with_dof!(@arms $dof, $n, $body, $other; 1 2 3 4 5 6 7 8 9 10 11 12)
    };
    (@arms $dof:expr, $n:ident, $body:expr, $other:expr; $($k:literal)*) => {
        match $dof {
            $(
                $k => {
                    const $n: usize = $k;
                    $body
                }
            )*
            _ => $other,
        }
    };
}
