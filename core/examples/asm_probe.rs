use std::hint::black_box;
use symdyn_core::math::sin_cos_array;
#[inline(never)] pub fn n1(x: [f64; 1]) -> ([f64; 1], [f64; 1]) { sin_cos_array(x) }
#[inline(never)] pub fn n2(x: [f64; 2]) -> ([f64; 2], [f64; 2]) { sin_cos_array(x) }
#[inline(never)] pub fn n3(x: [f64; 3]) -> ([f64; 3], [f64; 3]) { sin_cos_array(x) }
#[inline(never)] pub fn n4(x: [f64; 4]) -> ([f64; 4], [f64; 4]) { sin_cos_array(x) }
#[inline(never)] pub fn n6(x: [f64; 6]) -> ([f64; 6], [f64; 6]) { sin_cos_array(x) }
#[inline(never)] pub fn n7(x: [f64; 7]) -> ([f64; 7], [f64; 7]) { sin_cos_array(x) }
fn main() {
    black_box(n8(black_box([1.0; 8]))); black_box(n12(black_box([1.0; 12])));
    black_box(n1(black_box([1.0]))); black_box(n2(black_box([1.0; 2]))); black_box(n3(black_box([1.0; 3])));
    black_box(n4(black_box([1.0; 4]))); black_box(n6(black_box([1.0; 6]))); black_box(n7(black_box([1.0; 7])));
}
#[inline(never)] pub fn n8(x: [f64; 8]) -> ([f64; 8], [f64; 8]) { sin_cos_array(x) }
#[inline(never)] pub fn n12(x: [f64; 12]) -> ([f64; 12], [f64; 12]) { sin_cos_array(x) }
