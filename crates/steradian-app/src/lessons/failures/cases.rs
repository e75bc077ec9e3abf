//! The failure gallery's cases (a)–(i) in lecture order: their scenes, seeds and runs, and
//! the words of each (title, why it fails, axes, reference) in both languages.

use glam::DVec3;
use steradian::geometry::{Receiver, Rectangle, Shape};
use steradian::radiometry::{Emitter, Sky, SkyModel};
use steradian::scene::Scene;

use crate::i18n::Lang;

/// Runs per N of the gallery's Monte Carlo convergence studies.
pub const RUNS: u32 = 8;

/// The seed of the gallery's studies (and of the pole picture).
pub const SEED: u64 = 2026;

/// The cases of the gallery, in lecture order (a)–(i).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Case {
    /// (a) A 10 × 10 light 1e−3 above the receiver: area sampling against solid-angle
    /// sampling, relative RMSE against N.
    CloseLight,
    /// (b) A 0.01 × 0.01 light 10 away (Ω ≈ 1e−6 sr): uniform hemisphere sampling against
    /// solid-angle sampling, relative RMSE against N.
    TinyFarLight,
    /// (c) A vertical 1 × 1 light at x = 1 moved down through the horizon: Lambert's
    /// formula unclipped against the core's clipped value, E against the centre height.
    Grazing,
    /// (d) Uniform sky: uniform (θ, φ) with sinθ forgotten against the same with it,
    /// relative RMSE against N.
    Pole,
    /// (e) A unit square face-on: dA cosθ/r² against the exact solid angle, ω (sr) and
    /// the approximation's |relative error| against r.
    SmallPatch,
    /// (f) The on-axis disk far away: the textbook 2π(1 − d/√(d²+R²)) in f32 and f64
    /// against the stable form in f32, relative error against d/R.
    F32Distance,
    /// (g) The thin edge-on strip (Ω = 5.9e−4 sr): pbrt-v4's small-rectangle fallback
    /// against solid-angle sampling, relative RMSE against N.
    SmallRectangleFallback,
    /// (h) The unit square light: midpoint quadrature in (θ, φ) across the light's edge
    /// against jittered solid-angle sampling, relative error against N.
    MidpointEdge,
    /// (i) The lamp half hidden by a blocker (the `blocker` preset): area sampling without
    /// the shadow ray against area sampling with it, relative RMSE against N.
    VisibilityForgotten,
}

impl Case {
    /// Every case, (a)–(i).
    pub const ALL: [Self; 9] = [
        Self::CloseLight,
        Self::TinyFarLight,
        Self::Grazing,
        Self::Pole,
        Self::SmallPatch,
        Self::F32Distance,
        Self::SmallRectangleFallback,
        Self::MidpointEdge,
        Self::VisibilityForgotten,
    ];

    /// A stable name (`close-light`, …), saved with the lesson.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::CloseLight => "close-light",
            Self::TinyFarLight => "tiny-far-light",
            Self::Grazing => "grazing",
            Self::Pole => "pole",
            Self::SmallPatch => "small-patch",
            Self::F32Distance => "f32-distance",
            Self::SmallRectangleFallback => "small-rectangle-fallback",
            Self::MidpointEdge => "midpoint-edge",
            Self::VisibilityForgotten => "visibility-forgotten",
        }
    }

    /// Whether the case's axes are logarithmic (x, y).
    #[must_use]
    pub fn log_axes(self) -> (bool, bool) {
        match self {
            Self::Grazing => (false, false),
            _ => (true, true),
        }
    }

    /// The scene of a case with a scene (receiver at the origin, normal +Z, L = 1);
    /// `None` for the analytic cases (grazing, small patch, f32).
    ///
    /// # Errors
    /// The core's error for the scene (none for the built-in values).
    pub fn scene(self) -> steradian::Result<Option<Scene>> {
        let scene = match self {
            Self::CloseLight => rect_scene(
                DVec3::new(-5.0, -5.0, 1e-3),
                [DVec3::new(10.0, 0.0, 0.0), DVec3::new(0.0, 10.0, 0.0)],
            )?,
            Self::TinyFarLight => rect_scene(
                DVec3::new(-0.005, -0.005, 10.0),
                [DVec3::new(0.01, 0.0, 0.0), DVec3::new(0.0, 0.01, 0.0)],
            )?,
            Self::SmallRectangleFallback => rect_scene(
                DVec3::new(0.2, -0.0005, 0.05),
                [DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 0.001, 0.0)],
            )?,
            Self::MidpointEdge => Scene::unit_square(),
            Self::VisibilityForgotten => Scene::from_toml_str(BLOCKER)?,
            Self::Pole => Scene::new(
                Receiver::new(DVec3::ZERO, DVec3::Z)?,
                Some(Sky::new(SkyModel::Uniform, 1.0)?),
                Vec::new(),
            )?,
            Self::Grazing | Self::SmallPatch | Self::F32Distance => return Ok(None),
        };
        Ok(Some(scene))
    }
}

/// The lamp half hidden by a blocker (E = 0.376137 W/m², half the unoccluded 0.752275).
const BLOCKER: &str = include_str!("../../../../../assets/scenes/blocker.toml");

fn rect_scene(corner: DVec3, edges: [DVec3; 2]) -> steradian::Result<Scene> {
    let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    let rect = Rectangle::new(corner, edges)?;
    Scene::new(
        receiver,
        None,
        vec![Emitter::new(Shape::Rectangle(rect), 1.0, true)?],
    )
}

/// The list entry of a case.
#[must_use]
pub fn case_title(case: Case, lang: Lang) -> &'static str {
    match case {
        Case::CloseLight => lang.tr(
            "(а) Источник вплотную к приёмнику",
            "(a) Light close to the receiver",
        ),
        Case::TinyFarLight => lang.tr("(б) Маленький далёкий источник", "(b) A tiny far light"),
        Case::Grazing => lang.tr("(в) Источник у горизонта", "(c) A light at the horizon"),
        Case::Pole => lang.tr("(г) Полюс сетки (θ, φ)", "(d) The (θ, φ) pole"),
        Case::SmallPatch => lang.tr(
            "(д) Малая площадка вблизи",
            "(e) The small patch at close range",
        ),
        Case::F32Distance => lang.tr(
            "(е) Формулы из учебника в f32 вдали",
            "(f) Textbook formulas in f32 far away",
        ),
        Case::SmallRectangleFallback => lang.tr(
            "(ж) Запасной путь pbrt-v4 для малых прямоугольников",
            "(g) pbrt-v4's small-rectangle fallback",
        ),
        Case::MidpointEdge => lang.tr(
            "(з) Средние точки на краю источника",
            "(h) Midpoint quadrature on a light's edge",
        ),
        Case::VisibilityForgotten => lang.tr(
            "(и) Интеграл по площади без видимости",
            "(i) The area form without visibility",
        ),
    }
}

/// One sentence on why the method fails and the other does not.
#[must_use]
pub fn case_why(case: Case, lang: Lang) -> &'static str {
    match case {
        Case::CloseLight => lang.tr(
            "Выборка по площади придаёт точке вес cosθi cosθo/R²: у самого приёмника R стремится к 0, \
             и редкие точки прямо над ним дают огромные веса; выборка по телесному углу \
             распределяет направления равномерно и на R² не делит.",
            "Area sampling weighs a point by cosθi cosθo/R²: next to the receiver R tends to 0 and \
             the rare points right above it carry huge weights; solid-angle sampling \
             spreads directions evenly and never divides by R².",
        ),
        Case::TinyFarLight => lang.tr(
            "Случайное направление попадает в источник с вероятностью Ω/2π (здесь одна из \
             миллионов), и оценка долго равна нулю; выборка по телесному углу берёт \
             направления только внутри Ω.",
            "A random direction hits the light with probability Ω/2π (here one in \
             millions), so the estimate stays 0 for long; solid-angle sampling draws \
             directions inside Ω only.",
        ),
        Case::Grazing => lang.tr(
            "Формула Ламберта без отсечения считает часть под горизонтом с отрицательным \
             cosθ и вычитает её (а ниже горизонта берёт модуль); ядро сначала отсекает \
             многоугольник плоскостью приёмника.",
            "Lambert's formula unclipped counts the part below the horizon with a negative \
             cosθ and subtracts it (and below the horizon takes the absolute value); the \
             core clips the polygon at the receiver's plane first.",
        ),
        Case::Pole => lang.tr(
            "Равномерные θ и φ сгущаются у полюса; без якобиана sinθ все точки получают \
             одинаковый вес, и оценка сходится к 2π L₀ вместо π L₀ (отн. ошибка 1), а с sinθ \
             в плотности — к верному значению.",
            "Uniform θ and φ crowd the pole; without the sinθ Jacobian every point weighs \
             the same and the estimate converges to 2π L₀ instead of π L₀ (relative error \
             1), with sinθ in the pdf to the right value.",
        ),
        Case::SmallPatch => lang.tr(
            "dA cosθ/r² растёт как 1/r² без предела, а точный телесный угол квадрата не \
             больше 2π: формула годится лишь при s, много меньшем r.",
            "dA cosθ/r² grows like 1/r² without bound while the square's exact solid angle \
             stays below 2π: the formula holds only for s much smaller than r.",
        ),
        Case::F32Distance => lang.tr(
            "1 − d/√(d²+R²) вычитает почти равные числа: в f32 разность обнуляется уже при \
             d ≈ 1e4 R, в f64 — при 1e8 R; форма 2πR²/(s(s+d)) ничего не вычитает и \
             точна при любом d.",
            "1 − d/√(d²+R²) subtracts nearly equal numbers: in f32 the difference is 0 from \
             d ≈ 1e4 R, in f64 from 1e8 R; the form 2πR²/(s(s+d)) subtracts nothing and \
             is accurate at any d.",
        ),
        Case::SmallRectangleFallback => lang.tr(
            "При Ω < 1e-3 ср pbrt-v4 берёт равномерные точки на площади, но плотность 1/Ω \
             по телесному углу: для узкой полоски под скользящим углом это смещение около \
             −64 %, и с ростом N оно не убывает.",
            "Below Ω = 1e-3 sr pbrt-v4 draws uniform points on the area but reports the \
             solid-angle pdf 1/Ω: for a thin strip seen edge-on that is a bias of about \
             −64 %, which does not fall as N grows.",
        ),
        Case::MidpointEdge => lang.tr(
            "Край источника пересекает ячейки сетки то так, то иначе: ошибка правила \
             средних точек скачет и не монотонна по N; стратифицированная выборка по \
             телесному углу сходится гладко.",
            "The light's edge cuts the grid's cells differently at every N: the midpoint \
             rule's error jumps and is not monotone in N; stratified solid-angle sampling \
             converges smoothly.",
        ),
        Case::VisibilityForgotten => lang.tr(
            "Переход к интегралу по площади верен, только если источник виден целиком: без \
             луча тени преграда не скрывает ничего, и оценка сходится к сумме частей \
             (здесь к удвоенному E, отн. ошибка 1); с лучом тени V(p, x) — к верному E.",
            "The area form holds only when the whole lamp is seen: without the shadow ray \
             the blocker hides nothing and the estimate converges to the sum of the parts \
             (here twice E, relative error 1); with the shadow ray V(p, x) to the right E.",
        ),
    }
}

/// The axis labels of a case (x, y).
#[must_use]
pub fn case_axes(case: Case, lang: Lang) -> (&'static str, &'static str) {
    match case {
        Case::CloseLight
        | Case::TinyFarLight
        | Case::Pole
        | Case::SmallRectangleFallback
        | Case::MidpointEdge
        | Case::VisibilityForgotten => ("N", lang.tr("отн. RMSE", "relative RMSE")),
        Case::Grazing => (
            lang.tr(
                "высота центра источника z",
                "height of the light's centre z",
            ),
            lang.tr("E, Вт/м²", "E, W/m²"),
        ),
        Case::SmallPatch => (
            lang.tr("расстояние r (s = 1)", "distance r (s = 1)"),
            lang.tr("ω, ср;  |отн. ошибка|", "ω, sr;  |relative error|"),
        ),
        Case::F32Distance => ("d/R", lang.tr("|отн. ошибка|", "|relative error|")),
    }
}

/// What the reference value of a case is.
#[must_use]
pub fn case_reference_name(case: Case, lang: Lang) -> &'static str {
    match case {
        Case::Grazing => lang.tr("точное E при z = 0", "exact E at z = 0"),
        Case::SmallPatch => lang.tr("точный ω при r = 1", "exact ω at r = 1"),
        Case::F32Distance => "",
        _ => lang.tr("точное E сцены", "the scene's exact E"),
    }
}

/// The symbol of a case's x axis in the readouts.
#[must_use]
pub fn case_x_symbol(case: Case) -> &'static str {
    match case {
        Case::Grazing => "z",
        Case::SmallPatch => "r",
        Case::F32Distance => "d/R",
        _ => "N",
    }
}
