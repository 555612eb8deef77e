//! The `symdyn` command.

#![forbid(unsafe_code)]

fn main() {
    println!("symdyn: the command-line interface lands with issue 6");
}
