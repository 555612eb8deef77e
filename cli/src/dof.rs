//! Dispatch from a robot's run-time number of joints to the const generic
//! `N` the models are written for.

/// Expands `$body` with `const $n: usize` bound to `$dof` for every DOF the
/// model supports (1 to `symdyn_model::MAX_DOF`); evaluates `$other` when
/// `$dof` is outside that range.
macro_rules! with_dof {
    ($dof:expr, $n:ident => $body:expr, _ => $other:expr) => {
        match $dof {
            1 => {
                const $n: usize = 1;
                $body
            }
            2 => {
                const $n: usize = 2;
                $body
            }
            3 => {
                const $n: usize = 3;
                $body
            }
            4 => {
                const $n: usize = 4;
                $body
            }
            5 => {
                const $n: usize = 5;
                $body
            }
            6 => {
                const $n: usize = 6;
                $body
            }
            7 => {
                const $n: usize = 7;
                $body
            }
            8 => {
                const $n: usize = 8;
                $body
            }
            9 => {
                const $n: usize = 9;
                $body
            }
            10 => {
                const $n: usize = 10;
                $body
            }
            11 => {
                const $n: usize = 11;
                $body
            }
            12 => {
                const $n: usize = 12;
                $body
            }
            _ => $other,
        }
    };
}

pub(crate) use with_dof;

#[cfg(test)]
mod tests {
    #[test]
    fn every_supported_dof_reaches_its_const() {
        for dof in 1..=symdyn_model::MAX_DOF {
            let n = with_dof!(dof, N => N, _ => 0);
            assert_eq!(n, dof);
        }
        assert_eq!(with_dof!(symdyn_model::MAX_DOF + 1, N => N, _ => 0), 0);
    }
}
