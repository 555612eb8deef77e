//! Dispatch from a robot's run-time number of joints to the const generic
//! `N` the models are written for: `symdyn-core`'s `with_dof!` (one arm per
//! DOF from 1 to `symdyn_model::MAX_DOF`, `$other` outside that range).

pub(crate) use symdyn_core::with_dof;

#[cfg(test)]
mod tests {
    use super::with_dof;

    #[test]
    fn every_supported_dof_reaches_its_const() {
        for dof in 1..=symdyn_model::MAX_DOF {
            let n = with_dof!(dof, N => N, _ => 0);
            assert_eq!(n, dof);
        }
        assert_eq!(with_dof!(symdyn_model::MAX_DOF + 1, N => N, _ => 0), 0);
    }
}
