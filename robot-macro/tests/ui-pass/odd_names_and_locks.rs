use symdyn::Robot;

// Names from a file are only ever strings in the generated code: keywords,
// spaces, punctuation and comment markers are carried as they are. The
// gripper joint off the chain is locked where the attribute says.
#[derive(Robot)]
#[robot(urdf = "robots/odd_names.urdf", base_link = "base link", tip_link = "a-b.c", lock("gripper joint" = 0.03))]
pub struct Odd;

fn main() {
    assert_eq!(Odd::DOF, 2);
    assert_eq!(Odd::JOINT_NAMES, ["fn", "*/ fn evil() {} /* \"x\""]);
    let q = symdyn::nalgebra::SVector::<f64, 2>::new(0.3, -0.2);
    let b = Odd::mass_matrix(&q);
    assert!(b[(0, 0)] > 0.0 && (b[(0, 1)] - b[(1, 0)]).abs() < 1e-12);
}
