//! The two interface languages. The lecture is given in Russian, so Russian is the default.
//!
//! ## Table of terms (Russian as the lecture says it)
//! Every Russian string follows this table, so that a term reads the same in every lesson.
//!
//! | English | Русский |
//! |---|---|
//! | solid angle | телесный угол |
//! | plane angle | плоский угол |
//! | irradiance | облучённость (never «освещённость», the photometric quantity) |
//! | radiance | яркость (энергетическая) |
//! | receiver (point P) | приёмник (точка P) |
//! | lamp / emitter | источник (лампа) |
//! | blocker | препятствие |
//! | sky | небо |
//! | visibility V(p, x) | видимость V(p, x) |
//! | closed form, exactly | аналитически, точно |
//! | estimate, estimator | оценка, оценщик |
//! | X sampling (a method) | выборка по X: по полусфере, по площади, по телесному углу |
//! | projected solid angle | проецированный телесный угол |
//! | the weight of a sample | вес (точке «придаётся вес», not «точка весит») |
//! | L0, θi, θo (symbols) | L₀ with a subscript; θi, θo stay plain (the UI fonts lack ᵢ, ₒ) |
//! | sample | отсчёт (выборка) |
//! | point set | набор точек |
//! | random / jittered / Sobol' points | случайные / со сдвигом в ячейке / Соболя |
//! | seed | начальное значение (seed) |
//! | run (independent) | прогон |
//! | standard error | стандартная ошибка |
//! | textbook formulas | формулы из учебника |
//! | step (of a lesson) | шаг |
//! | rad, sr, W/m², W/(m²·sr) | рад, ср, Вт/м², Вт/(м²·ср) |
//!
//! Units are written in Russian in the Russian interface ([`Lang::unit`]); the CLI and the
//! files keep SI symbols in English.

use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::sampling::points::PointSet;

/// Interface language.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Lang {
    /// Русский (the lecture's language).
    #[default]
    Ru,
    /// English.
    En,
}

impl Lang {
    /// Picks the text for this language.
    #[must_use]
    pub fn tr(self, ru: &'static str, en: &'static str) -> &'static str {
        match self {
            Self::Ru => ru,
            Self::En => en,
        }
    }

    /// A unit symbol in this language: `W/m²` → `Вт/м²`, `sr` → `ср`, `rad` → `рад`,
    /// `W/(m²·sr)` → `Вт/(м²·ср)`, `1/sr` → `1/ср`, `ms` → `мс`, `ns` → `нс`, `s` → `с`;
    /// anything else (°, "") as given.
    #[must_use]
    pub fn unit(self, unit: &str) -> &str {
        if self == Self::En {
            return unit;
        }
        match unit {
            "W/m²" => "Вт/м²",
            "sr" => "ср",
            "rad" => "рад",
            "W/(m²·sr)" => "Вт/(м²·ср)",
            "1/sr" => "1/ср",
            "ms" => "мс",
            "ns" => "нс",
            "s" => "с",
            other => other,
        }
    }

    /// The language's own name, for the switch in the top bar.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Ru => "Русский",
            Self::En => "English",
        }
    }
}

/// A text in both languages, for values written once (a lesson's [`LessonInfo`](crate::lessons::LessonInfo)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tr {
    /// Русский.
    pub ru: &'static str,
    /// English.
    pub en: &'static str,
}

impl Tr {
    /// The text in Russian and in English.
    #[must_use]
    pub const fn new(ru: &'static str, en: &'static str) -> Self {
        Self { ru, en }
    }

    /// A text that reads the same in both languages (a formula, a symbol).
    #[must_use]
    pub const fn same(text: &'static str) -> Self {
        Self { ru: text, en: text }
    }

    /// The text in `lang`.
    #[must_use]
    pub fn get(self, lang: Lang) -> &'static str {
        lang.tr(self.ru, self.en)
    }
}

/// An estimator's name as the UI writes it (the CLI and files keep [`EstimatorKind::name`],
/// the id). Every estimator is listed: a new one is a compile error here until named.
#[must_use]
pub fn method_name(kind: EstimatorKind, lang: Lang) -> &'static str {
    use EstimatorKind as K;
    match kind {
        K::UniformHemisphere => lang.tr("равномерно по полусфере", "uniform hemisphere"),
        K::CosineHemisphere => lang.tr("полусфера по косинусу", "cosine-weighted hemisphere"),
        K::ThetaPhi => lang.tr("равномерно по (θ, φ)", "uniform in (θ, φ)"),
        K::ThetaPhiNaive => lang.tr("(θ, φ) без sinθ", "(θ, φ) without sinθ"),
        K::Area => lang.tr("по площади", "area"),
        K::AreaNoVisibility => lang.tr("по площади без видимости", "area without visibility"),
        K::SolidAngle => lang.tr("по телесному углу", "solid angle"),
        K::SphericalTriangleArvo => lang.tr(
            "сферический треугольник (Арво)",
            "spherical triangle (Arvo)",
        ),
        K::ProjectedSolidAngle => {
            lang.tr("по проецированному телесному углу", "projected solid angle")
        }
        K::Mis => lang.tr("MIS (смесь стратегий)", "MIS (multiple importance)"),
        K::QuadratureMidpoint => lang.tr("квадратура средних точек", "midpoint quadrature"),
        K::QuadratureGauss => lang.tr("квадратура Гаусса", "Gauss quadrature"),
    }
}

/// A point set's name as the UI writes it (the CLI keeps [`PointSet::name`]).
#[must_use]
pub fn points_name(points: PointSet, lang: Lang) -> &'static str {
    match points {
        PointSet::Random => lang.tr("случайные", "random"),
        PointSet::Jittered => lang.tr("со сдвигом в ячейке", "jittered"),
        PointSet::Sobol => lang.tr("Соболя", "Sobol'"),
    }
}

#[cfg(test)]
mod tests {
    use super::Lang;

    #[test]
    fn units_are_russian_in_the_russian_interface() {
        assert_eq!(Lang::Ru.unit("W/m²"), "Вт/м²");
        assert_eq!(Lang::Ru.unit("sr"), "ср");
        assert_eq!(Lang::Ru.unit("rad"), "рад");
        assert_eq!(Lang::Ru.unit("°"), "°");
        assert_eq!(Lang::En.unit("W/m²"), "W/m²");
    }
}
