//! The curves of the failure gallery: a typed id per curve, translated by one exhaustive
//! match (a curve without a translation does not compile), and the points computed so far.

use steradian::estimate::estimators::EstimatorKind;

use crate::i18n::Lang;

/// Which curve a series is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SeriesId {
    /// An estimator of the core on random points, named as the command line spells it.
    Estimator(EstimatorKind),
    /// Solid-angle sampling on jittered points.
    SolidAngleJittered,
    /// Lambert's polygon formula without clipping at the horizon.
    LambertUnclipped,
    /// The core's polygon formula, clipped at the horizon.
    Clipped,
    /// The small-patch form dA cosθ / r².
    SmallPatchForm,
    /// The exact solid angle ω of the square.
    ExactOmega,
    /// |relative error| of dA cosθ / r².
    SmallPatchError,
    /// The textbook disk form 2π(1 − d/√(d²+R²)) in f32.
    TextbookF32,
    /// The textbook disk form in f64.
    TextbookF64,
    /// The stable disk form 2πR²/(s(s+d)) in f32.
    StableF32,
    /// pbrt-v4's small-rectangle fallback: area points with the solid-angle pdf.
    PbrtFallback,
}

impl SeriesId {
    /// The curve's name in the interface language (estimators by their translated
    /// names, `i18n::method_name`).
    #[must_use]
    pub fn label(self, lang: Lang) -> &'static str {
        match self {
            Self::Estimator(k) => crate::i18n::method_name(k, lang),
            Self::SolidAngleJittered => lang.tr(
                "по телесному углу, со сдвигом в ячейке",
                "solid angle, jittered",
            ),
            Self::LambertUnclipped => lang.tr("Ламберт без отсечения", "Lambert, unclipped"),
            Self::Clipped => lang.tr("с отсечением по горизонту", "clipped at the horizon"),
            Self::SmallPatchForm => "dA cosθ / r²",
            Self::ExactOmega => lang.tr("точный ω", "exact ω"),
            Self::SmallPatchError => lang.tr(
                "|отн. ошибка| dA cosθ / r²",
                "|relative error| of dA cosθ / r²",
            ),
            Self::TextbookF32 => "2π(1 − d/√(d²+R²)), f32",
            Self::TextbookF64 => "2π(1 − d/√(d²+R²)), f64",
            Self::StableF32 => "2πR²/(s(s+d)), f32",
            Self::PbrtFallback => lang.tr(
                "pbrt-v4: точки на площади, pdf 1/Ω",
                "pbrt-v4 fallback: area points, pdf 1/Ω",
            ),
        }
    }
}

/// One curve of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Which curve.
    pub id: SeriesId,
    /// True for the method that fails, false for the one that does not.
    pub fails: bool,
    /// (x, y) points, in the order computed; values ≤ 0 are kept as they are (the plot
    /// leaves them out of a logarithmic axis).
    pub points: Vec<[f64; 2]>,
}

impl Series {
    /// An empty curve.
    #[must_use]
    pub fn new(id: SeriesId, fails: bool) -> Self {
        Self {
            id,
            fails,
            points: Vec::new(),
        }
    }
}
