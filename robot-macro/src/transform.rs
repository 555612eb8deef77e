//! The base and tool transforms: `translate(x, y, z)`, `rpy(r, p, y)`,
//! `rot_x(a)`, `rot_y(a)`, `rot_z(a)`, `rotation([[…], […], […]])`, and their
//! products with `*` (applied left to right, as matrices multiply).

use crate::constant::{self, Const, ValueError};
use crate::parse::{BinOp, Value, ValueKind};
use symdyn_model::Transform;

const HELP: &str = "write `translate(x, y, z)`, `rpy(roll, pitch, yaw)`, `rot_x(angle)`, `rot_y(angle)`, `rot_z(angle)`, `rotation([[…], […], […]])` or a product of them with `*`";

/// Evaluates a transform value.
pub fn transform(value: &Value) -> Result<Transform, ValueError> {
    match &value.kind {
        ValueKind::Binary(l, BinOp::Mul, r) => Ok(transform(l)?.compose(&transform(r)?)),
        ValueKind::Call(f, args) => {
            let arity = |n: usize| {
                if args.len() == n {
                    Ok(())
                } else {
                    Err(ValueError {
                        span: value.span,
                        message: format!("`{f}` takes {n} arguments, found {}", args.len()),
                    })
                }
            };
            match f.to_string().as_str() {
                "translate" => {
                    arity(3)?;
                    let mut t = [0.0; 3];
                    for (t, a) in t.iter_mut().zip(args) {
                        *t = constant::number(a)?;
                    }
                    Ok(Transform::translation(t))
                }
                "rpy" => {
                    arity(3)?;
                    let [r, p, y] = [&args[0], &args[1], &args[2]].map(constant::constant);
                    // R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention.
                    Ok(rot(2, y?).compose(&rot(1, p?)).compose(&rot(0, r?)))
                }
                "rot_x" | "rot_y" | "rot_z" => {
                    arity(1)?;
                    let axis = usize::from(f == "rot_y") + 2 * usize::from(f == "rot_z");
                    Ok(rot(axis, constant::constant(&args[0])?))
                }
                "rotation" => {
                    arity(1)?;
                    rotation(&args[0])
                }
                _ => Err(ValueError {
                    span: f.span(),
                    message: format!("unknown transform `{f}`: {HELP}"),
                }),
            }
        }
        _ => Err(ValueError {
            span: value.span,
            message: format!("not a transform: {HELP}"),
        }),
    }
}

/// Rotation by `angle` about axis 0 (x), 1 (y) or 2 (z); exact at quarter turns.
fn rot(axis: usize, angle: Const) -> Transform {
    let (s, c) = angle.sin_cos();
    let rotation = match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    };
    Transform {
        rotation,
        translation: [0.0; 3],
    }
}

fn rotation(value: &Value) -> Result<Transform, ValueError> {
    let rows = match &value.kind {
        ValueKind::List(rows) if rows.len() == 3 => rows,
        _ => {
            return Err(ValueError {
                span: value.span,
                message: "a rotation is three rows of three numbers: `rotation([[1, 0, 0], [0, 1, 0], [0, 0, 1]])`".into(),
            });
        }
    };
    let mut r = [[0.0; 3]; 3];
    for (out, row) in r.iter_mut().zip(rows) {
        *out = constant::numbers::<3>(row, "a row of the rotation")?;
    }
    // Orthonormal with determinant +1, to rounding of the printed digits.
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| r[i][k] * r[j][k]).sum();
            worst = worst.max((dot - f64::from(u8::from(i == j))).abs());
        }
    }
    let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    if worst > 1e-6 || det < 0.0 {
        return Err(ValueError {
            span: value.span,
            message: format!(
                "not a rotation matrix (rows must be orthonormal with determinant +1; off by {worst:.1e}, determinant {det:.3})"
            ),
        });
    }
    Ok(Transform {
        rotation: r,
        translation: [0.0; 3],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(src: &str) -> Transform {
        transform(&syn::parse_str::<Value>(src).unwrap())
            .unwrap_or_else(|e| panic!("{}", e.message))
    }

    #[test]
    fn quarter_turns_are_exact_and_products_compose() {
        let t = eval("translate(0, 0, 0.15) * rot_z(PI/2)");
        assert_eq!(
            t.rotation,
            [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
        );
        assert_eq!(t.translation, [0.0, 0.0, 0.15]);
        // The translation of the right factor is rotated by the left one.
        let u = eval("rot_z(PI/2) * translate(1, 0, 0)");
        assert_eq!(u.translation, [0.0, 1.0, 0.0]);
    }

    #[test]
    fn rpy_matches_the_urdf_convention() {
        let t = eval("rpy(0.1, 0.2, 0.3)");
        let expected = Transform::from_rpy([0.1, 0.2, 0.3], [0.0; 3]);
        for i in 0..3 {
            for j in 0..3 {
                assert!((t.rotation[i][j] - expected.rotation[i][j]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn a_non_orthonormal_rotation_is_rejected() {
        let v = syn::parse_str::<Value>("rotation([[1, 0, 0], [0, 2, 0], [0, 0, 1]])").unwrap();
        assert!(transform(&v).is_err());
        let v = syn::parse_str::<Value>("rotation([[1, 0, 0], [0, 1, 0], [0, 0, -1]])").unwrap();
        assert!(transform(&v).is_err());
    }
}
