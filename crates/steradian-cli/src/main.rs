//! `steradian`: the command-line face of the steradian core.
fn main() {
    println!("steradian");
}
