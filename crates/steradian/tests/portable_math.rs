//! Native and wasm32 results are bit-identical only if every transcendental function the
//! core calls comes from the same implementation on both: the `libm` crate, through
//! `steradian::math::Portable`. This test reads the core's sources and fails on any call
//! of `f64::sin`, `atan2`, `exp`, … that would go to the platform's C library instead.
//! (The browser test compares a wasm run with the native CLI number by number.)

use std::path::Path;

const STD_CALLS: [&str; 20] = [
    ".sin(",
    ".cos(",
    ".tan(",
    ".sin_cos(",
    ".asin(",
    ".acos(",
    ".atan(",
    ".atan2(",
    ".exp(",
    ".exp_m1(",
    ".exp2(",
    ".ln(",
    ".ln_1p(",
    ".log10(",
    ".log2(",
    ".hypot(",
    ".powf(",
    ".cbrt(",
    ".sinh(",
    ".tanh(",
];

fn scan(dir: &Path, found: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).expect("source folder") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            scan(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).expect("source file");
            for (i, line) in text.lines().enumerate() {
                let code = line.trim_start();
                if code.starts_with("//") {
                    continue;
                }
                for call in STD_CALLS {
                    if code.contains(call) {
                        found.push(format!("{}:{}: {}", path.display(), i + 1, code));
                    }
                }
            }
        }
    }
}

#[test]
fn the_core_calls_no_platform_transcendental_function() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut found = Vec::new();
    scan(&src, &mut found);
    assert!(
        found.is_empty(),
        "use the math::Portable methods (sin_p, atan2_p, …) instead:\n{}",
        found.join("\n")
    );
}

#[test]
fn portable_functions_agree_with_std_to_an_ulp() {
    use steradian::math::Portable as _;
    let ulp = |a: f64, b: f64| a.to_bits().abs_diff(b.to_bits());
    let mut x = 0.1_f64;
    for _ in 0..1000 {
        x = (x * 1.618_033_988_749_895 + 0.3).rem_euclid(7.0) - 3.5;
        assert!(ulp(x.sin_p(), x.sin()) <= 1, "sin({x})");
        assert!(ulp(x.cos_p(), x.cos()) <= 1, "cos({x})");
        assert!(ulp(x.atan2_p(0.7), x.atan2(0.7)) <= 1, "atan2({x}, 0.7)");
        assert!(ulp(x.exp_p(), x.exp()) <= 1, "exp({x})");
        assert!(ulp(x.abs().ln_p(), x.abs().ln()) <= 1, "ln(|{x}|)");
        let y = x / 3.5;
        assert!(ulp(y.asin_p(), y.asin()) <= 1, "asin({y})");
        assert!(ulp(y.acos_p(), y.acos()) <= 1, "acos({y})");
    }
}
