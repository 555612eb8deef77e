//! The serial chain `base → tip` of a URDF tree, with everything else
//! reduced as Pinocchio's `buildReducedModel` does: every movable joint off
//! the path is locked (at its zero clamped into its limits, at a value the
//! user gives, or, for a `<mimic>` joint, at `multiplier · master + offset`),
//! and each link off the path is merged, at the locked pose, into the moving
//! path link it hangs from. Links rigid with the fixed base are listed only.

use std::collections::{HashMap, HashSet};

use nalgebra::{Rotation3, Unit, Vector3};

use super::UrdfError;
use super::body::Body;
use super::tree::{Tree, is_movable};
use crate::spec::{
    Drive, Geometry, Joint, JointKind, Limits, Link, LockSource, Reduction, Spec, Transform,
};

/// Reads the chain and reduces the rest of the tree into it.
pub(crate) fn chain(
    tree: &Tree,
    base: &str,
    tip: &str,
    locks: &[(String, f64)],
) -> Result<Spec, UrdfError> {
    let path = tree.path(base, tip)?;
    let on_path: HashSet<&str> = path.iter().map(|j| j.name.as_str()).collect();
    let locked = lock_values(tree, base, &on_path, locks)?;
    for joint in path.iter().filter(|j| is_movable(j)) {
        if let Some(mimic) = &joint.mimic {
            return Err(UrdfError::at_joint(
                &joint.name,
                format!(
                    "joint `{}` on the chain mimics `{}` (q = m·q_master + o): symdyn gives every chain joint its own coordinate; pick a tip link above it, or delete its <mimic> to make it an independent joint",
                    joint.name, mimic.joint
                ),
            ));
        }
    }

    let mut spec = Spec::new(tree.robot.name.clone());
    let mut reductions: Vec<Reduction> = tree
        .robot
        .joints
        .iter()
        .filter(|j| !is_movable(j))
        .filter_map(|j| {
            j.mimic.as_ref().map(|m| Reduction::FixedMimic {
                joint: j.name.clone(),
                master: m.joint.clone(),
            })
        })
        .collect();
    let mut bodies: Vec<Body> = Vec::new();
    // The pose of the current path link in the last moving link's frame (or
    // the base frame before the first movable joint).
    let mut pending = Transform::IDENTITY;
    let mut owner: Option<String> = None;
    let merge = |body: Option<&mut Body>,
                 owner: &Option<String>,
                 name: &str,
                 part: &Body,
                 lengthens: f64,
                 reductions: &mut Vec<Reduction>| {
        match (body, owner) {
            (Some(b), Some(into)) => {
                *b = b.merged(part);
                if part.mass != 0.0 {
                    reductions.push(Reduction::Merged {
                        link: name.to_string(),
                        into: into.clone(),
                        mass: part.mass,
                        distance: lengthens,
                    });
                }
            }
            _ => {
                if part.mass != 0.0 {
                    reductions.push(Reduction::OnBase {
                        link: name.to_string(),
                        mass: part.mass,
                    });
                }
            }
        }
    };
    let mut below_base: HashSet<&str> = HashSet::from([base]);
    let mut stack = vec![base];
    while let Some(at) = stack.pop() {
        for j in tree.children.get(at).into_iter().flatten() {
            below_base.insert(j.child.link.as_str());
            stack.push(j.child.link.as_str());
        }
    }
    for link in &tree.robot.links {
        if !below_base.contains(link.name.as_str()) {
            let part = tree.body(&link.name);
            merge(None, &None, &link.name, &part, 0.0, &mut reductions);
        }
    }
    side_branches(tree, base, &on_path, &locked, &mut |name, part, frame| {
        merge(None, &None, name, part, reach(frame), &mut reductions);
    })?;
    for joint in &path {
        let child = joint.child.link.as_str();
        let origin = pending.compose(&tree.origin(joint));
        let own = tree.body(child);
        if !is_movable(joint) {
            merge(
                bodies.last_mut(),
                &owner,
                child,
                &own.moved(&origin),
                // On the path: the chain already counts its offset.
                0.0,
                &mut reductions,
            );
            side_branches(tree, child, &on_path, &locked, &mut |name, part, frame| {
                merge(
                    bodies.last_mut(),
                    &owner,
                    name,
                    &part.moved(&origin),
                    reach(frame),
                    &mut reductions,
                );
            })?;
            pending = origin;
            continue;
        }
        spec.joints.push(movable(joint, origin)?);
        bodies.push(own);
        owner = Some(child.to_string());
        side_branches(tree, child, &on_path, &locked, &mut |name, part, frame| {
            merge(
                bodies.last_mut(),
                &owner,
                name,
                part,
                reach(frame),
                &mut reductions,
            );
        })?;
        pending = Transform::IDENTITY;
    }
    if spec.joints.is_empty() {
        return Err(UrdfError::at_link(
            tip,
            format!("no movable joint between `{base}` and `{tip}`"),
        ));
    }
    for (joint, body) in spec.joints.iter_mut().zip(&bodies) {
        joint.link = body.link();
    }
    spec.tool = pending;
    // Locked joints first, in file order, then what was merged where.
    let mut locked_lines: Vec<Reduction> = tree
        .robot
        .joints
        .iter()
        .filter_map(|j| {
            locked
                .get(j.name.as_str())
                .map(|&(value, source)| Reduction::Locked {
                    joint: j.name.clone(),
                    value,
                    source,
                })
        })
        .collect();
    locked_lines.extend(reductions);
    spec.reductions = locked_lines;
    Ok(spec)
}

/// A movable path joint as the spec's axis joint (its link filled in later).
fn movable(joint: &urdf_rs::Joint, origin: Transform) -> Result<Joint, UrdfError> {
    let kind = match joint.joint_type {
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        ref other => {
            return Err(UrdfError::at_joint(
                &joint.name,
                format!(
                    "joint `{}` is {other:?}: a serial chain has revolute, continuous, prismatic and fixed joints only",
                    joint.name
                ),
            ));
        }
    };
    let axis = unit_axis(joint)?;
    let limit = &joint.limit;
    let bounds = bounds(joint);
    if let Some([lo, hi]) = bounds
        && lo == hi
    {
        return Err(UrdfError::at_joint(
            &joint.name,
            format!(
                "joint `{}` on the chain has the limits [{lo}, {hi}], which leave it no motion: make it a fixed joint at that position, or end the chain before it",
                joint.name
            ),
        ));
    }
    let positive = |v: f64| (v > 0.0).then_some(v);
    let dynamics = joint.dynamics.as_ref();
    let friction = dynamics.map_or(0.0, |d| d.friction);
    Ok(Joint {
        name: Some(joint.name.clone()),
        kind,
        geometry: Geometry::Axis {
            origin,
            axis: axis.into_inner().into(),
        },
        limits: Limits {
            position: bounds,
            velocity: positive(limit.velocity),
            effort: positive(limit.effort),
        },
        drive: Drive {
            armature: 0.0,
            viscous: dynamics.map_or(0.0, |d| d.damping),
            coulomb: [friction, -friction],
        },
        link: Link::point_mass(0.0, [0.0; 3]),
    })
}

fn unit_axis(joint: &urdf_rs::Joint) -> Result<Unit<Vector3<f64>>, UrdfError> {
    let axis = Vector3::from(joint.axis.xyz.0);
    let fault = |what: &str| {
        UrdfError::at_joint(
            &joint.name,
            format!(
                "joint `{}` has the axis {:?}, which {what}",
                joint.name, joint.axis.xyz.0
            ),
        )
    };
    if !axis.iter().all(|x| x.is_finite()) {
        return Err(fault("is not a finite vector"));
    }
    // Scaled by its largest entry first: the norm of an axis above 1e154
    // (a direction like any other) would overflow.
    let largest = axis.amax();
    let scaled = if largest > 0.0 { axis / largest } else { axis };
    if scaled.norm() * largest <= 1e-12 {
        return Err(fault("has no direction"));
    }
    Ok(Unit::new_normalize(scaled))
}

/// How far a frame is from the frame it is expressed in: how much a branch
/// lengthens the chain where the centre-of-mass plausibility check looks.
fn reach(frame: &Transform) -> f64 {
    let [x, y, z] = frame.translation;
    (x * x + y * y + z * z).sqrt()
}

/// Calls `visit(link, body, frame)` for every link in the subtrees hanging
/// off path link `from` through joints off the path, `frame` the link's
/// pose in `from`'s frame at the locks, each body in `from`'s frame at the
/// locked pose.
fn side_branches(
    tree: &Tree,
    from: &str,
    on_path: &HashSet<&str>,
    locked: &HashMap<&str, (f64, LockSource)>,
    visit: &mut dyn FnMut(&str, &Body, &Transform),
) -> Result<(), UrdfError> {
    let mut stack = vec![(from, Transform::IDENTITY)];
    while let Some((at, pose_at)) = stack.pop() {
        for joint in tree.children.get(at).into_iter().flatten() {
            if on_path.contains(joint.name.as_str()) {
                continue;
            }
            let mut placement = pose_at.compose(&tree.origin(joint));
            if is_movable(joint) {
                let (value, _) = locked[joint.name.as_str()];
                placement = placement.compose(&motion(joint, value)?);
            }
            let child = joint.child.link.as_str();
            visit(child, &tree.body(child).moved(&placement), &placement);
            stack.push((child, placement));
        }
    }
    Ok(())
}

/// The joint's motion at coordinate `value`: a rotation about or a
/// translation along its unit axis.
fn motion(joint: &urdf_rs::Joint, value: f64) -> Result<Transform, UrdfError> {
    let axis = unit_axis(joint)?;
    Ok(match joint.joint_type {
        urdf_rs::JointType::Prismatic => Transform::translation((axis.into_inner() * value).into()),
        _ => {
            let r = Rotation3::from_axis_angle(&axis, value);
            Transform {
                rotation: std::array::from_fn(|i| std::array::from_fn(|k| r[(i, k)])),
                translation: [0.0; 3],
            }
        }
    })
}

/// The lock value of every movable joint below `base` and off the path.
fn lock_values<'a>(
    tree: &Tree<'a>,
    base: &str,
    on_path: &HashSet<&str>,
    locks: &[(String, f64)],
) -> Result<HashMap<&'a str, (f64, LockSource)>, UrdfError> {
    let mut below_base: Vec<&'a urdf_rs::Joint> = Vec::new();
    let mut stack = vec![base];
    while let Some(at) = stack.pop() {
        for j in tree.children.get(at).into_iter().flatten() {
            below_base.push(j);
            stack.push(j.child.link.as_str());
        }
    }
    let lockable: HashSet<&str> = below_base
        .iter()
        .filter(|j| is_movable(j) && !on_path.contains(j.name.as_str()))
        .map(|j| j.name.as_str())
        .collect();
    let mut given: HashMap<&str, f64> = HashMap::new();
    for (name, value) in locks {
        let Some(joint) = tree.joints.get(name.as_str()) else {
            return Err(UrdfError::at_joint(
                name,
                format!("`lock` names the joint `{name}`, which the URDF does not define"),
            ));
        };
        let why = if !is_movable(joint) {
            Some("it is a fixed joint")
        } else if on_path.contains(name.as_str()) {
            Some("it is on the chain and keeps its coordinate")
        } else if !lockable.contains(name.as_str()) {
            Some("it is not below the base link")
        } else if joint
            .mimic
            .as_ref()
            .is_some_and(|m| tree.joints.contains_key(m.joint.as_str()))
        {
            Some("it is a <mimic> joint: lock its master instead")
        } else {
            None
        };
        if let Some(why) = why {
            return Err(UrdfError::at_joint(
                name,
                format!("cannot lock joint `{name}`: {why}"),
            ));
        }
        if !value.is_finite() {
            return Err(UrdfError::at_joint(
                name,
                format!("joint `{name}` cannot be locked at {value}: not a finite number"),
            ));
        }
        if let Some([lo, hi]) = bounds(joint)
            && !(lo..=hi).contains(value)
        {
            return Err(UrdfError::at_joint(
                name,
                format!(
                    "joint `{name}` cannot be locked at {value}: outside its limits [{lo}, {hi}]"
                ),
            ));
        }
        if given.insert(name.as_str(), *value).is_some() {
            return Err(UrdfError::at_joint(
                name,
                format!("joint `{name}` is locked twice: give one value"),
            ));
        }
    }
    let mut values = HashMap::new();
    // Every joint's value once, however long the <mimic> chains.
    let mut resolved: HashMap<&'a str, (f64, LockSource)> = HashMap::new();
    for joint in below_base {
        let name = joint.name.as_str();
        if !lockable.contains(name) {
            continue;
        }
        if !matches!(
            joint.joint_type,
            urdf_rs::JointType::Revolute
                | urdf_rs::JointType::Continuous
                | urdf_rs::JointType::Prismatic
        ) {
            return Err(UrdfError::at_joint(
                name,
                format!(
                    "joint `{name}` off the chain is {:?}: symdyn locks revolute, continuous and prismatic joints only",
                    joint.joint_type
                ),
            ));
        }
        values.insert(name, resolve(tree, joint, on_path, &given, &mut resolved)?);
    }
    Ok(values)
}

/// What a joint's value is, before the masters it follows are known.
enum Value<'a> {
    /// Known: given, a default, or a mimic of a fixed master or one not in
    /// the file.
    Known(f64, LockSource),
    /// `multiplier · master + offset`.
    Mimics(&'a urdf_rs::Joint, f64, f64),
}

/// A lockable joint's value: given, mimic of its master (a fixed master is
/// at its zero), or zero clamped. Walks a chain of mimics without
/// recursion (a file may chain thousands), and `resolved` keeps every
/// joint's value for the next call, so all of them cost one walk.
fn resolve<'a>(
    tree: &Tree<'a>,
    joint: &'a urdf_rs::Joint,
    on_path: &HashSet<&str>,
    given: &HashMap<&str, f64>,
    resolved: &mut HashMap<&'a str, (f64, LockSource)>,
) -> Result<(f64, LockSource), UrdfError> {
    let mut followers: Vec<(&'a urdf_rs::Joint, f64, f64)> = Vec::new();
    let mut in_chain: HashSet<&str> = HashSet::new();
    let mut at = joint;
    let mut known = loop {
        if let Some(&known) = resolved.get(at.name.as_str()) {
            break known;
        }
        match value(tree, at, on_path, given)? {
            Value::Known(v, source) => break (v, source),
            Value::Mimics(master, multiplier, offset) => {
                if !in_chain.insert(at.name.as_str()) {
                    return Err(UrdfError::at_joint(
                        &at.name,
                        format!("the <mimic> joints from `{}` form a cycle", at.name),
                    ));
                }
                followers.push((at, multiplier, offset));
                at = master;
            }
        }
    };
    resolved.insert(at.name.as_str(), known);
    while let Some((follower, multiplier, offset)) = followers.pop() {
        known = (multiplier * known.0 + offset, LockSource::Mimic);
        resolved.insert(follower.name.as_str(), known);
    }
    Ok(known)
}

/// A joint's value as far as it is known without its master's.
fn value<'a>(
    tree: &Tree<'a>,
    joint: &'a urdf_rs::Joint,
    on_path: &HashSet<&str>,
    given: &HashMap<&str, f64>,
) -> Result<Value<'a>, UrdfError> {
    let name = joint.name.as_str();
    if let Some(mimic) = &joint.mimic {
        let Some(&master) = tree.joints.get(mimic.joint.as_str()) else {
            // Its master is not in the file, so only a given value places it.
            return match given.get(name) {
                Some(&v) => Ok(Value::Known(v, LockSource::User)),
                None => Err(UrdfError::at_joint(
                    name,
                    format!(
                        "joint `{name}` mimics `{}`, which the URDF does not define: give its value with `lock` (`--lock {name}=VALUE`), or delete its <mimic>",
                        mimic.joint
                    ),
                )),
            };
        };
        if is_movable(master) && on_path.contains(master.name.as_str()) {
            return Err(UrdfError::at_joint(
                name,
                format!(
                    "joint `{name}` off the chain mimics `{}` on the chain, so its links move with q: symdyn cannot lock it; delete its <mimic> to lock it independently",
                    master.name
                ),
            ));
        }
        let multiplier = mimic.multiplier.unwrap_or(1.0);
        let offset = mimic.offset.unwrap_or(0.0);
        // A fixed joint is its origin: the coordinate 0.
        if !is_movable(master) {
            return Ok(Value::Known(multiplier * 0.0 + offset, LockSource::Mimic));
        }
        return Ok(Value::Mimics(master, multiplier, offset));
    }
    if let Some(&v) = given.get(name) {
        return Ok(Value::Known(v, LockSource::User));
    }
    let value = bounds(joint).map_or(0.0, |[lo, hi]| 0.0f64.clamp(lo, hi));
    Ok(Value::Known(value, LockSource::Default))
}

/// `[lower, upper]` of a limited joint: revolute or prismatic with
/// `lower < upper`, or `lower = upper` other than 0 (a joint held at one
/// position). `[0, 0]` is what a URDF 1.0 `<limit>` without `lower` and
/// `upper` reads as, and what files write for "unlimited"
/// (example-robot-data's pendulums and wheels), so it bounds nothing (a
/// revolute joint without any `<limit>` is refused before: see `required`).
fn bounds(joint: &urdf_rs::Joint) -> Option<[f64; 2]> {
    let l = &joint.limit;
    let held = l.lower == l.upper && l.lower != 0.0;
    (matches!(
        joint.joint_type,
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Prismatic
    ) && (l.lower < l.upper || held))
        .then_some([l.lower, l.upper])
}
