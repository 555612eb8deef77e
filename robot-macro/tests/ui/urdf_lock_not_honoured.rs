use symdyn::Robot;

// Each lock that cannot be honoured is an error at its name.
#[derive(Robot)]
#[robot(urdf = "robots/gripper.urdf", base_link = "base", tip_link = "arm", lock(nonexistent = 0.0))]
pub struct Unknown;

#[derive(Robot)]
#[robot(urdf = "robots/gripper.urdf", base_link = "base", tip_link = "arm", lock(finger = 0.5))]
pub struct OutsideLimits;

#[derive(Robot)]
#[robot(spec = "robots/one_bad_mass.toml", lock(finger = 0.01))]
pub struct NotAUrdf;

fn main() {}
