use symdyn::Robot;

// `wrist` mimics `finger`: on the chain that would be a second coordinate
// tied to the first, which symdyn does not carry.
#[derive(Robot)]
#[robot(urdf = "robots/gripper.urdf", base_link = "base", tip_link = "hand")]
pub struct Arm;

fn main() {}
