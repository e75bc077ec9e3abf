//! Lesson 7 — spherical coordinates and E = π L₀: the hemisphere cut into an n_θ × n_φ
//! grid, each cell (sides h = dθ, w = sinθ dφ, so dω = sinθ dθ dφ) coloured by its
//! contribution L₀ cosθ sinθ dθ dφ; the Riemann sum against π L₀, and its error as the grid
//! refines, with and without sinθ, against Gauss–Legendre. All numbers from the core
//! (`steradian::estimate::quadrature`: the (θ, φ) cell sums and Gauss–Legendre).

use std::f64::consts::{FRAC_PI_2, TAU};

use eframe::egui::{self, Color32, Pos2, Stroke};
use serde::{Deserialize, Serialize};
use steradian::estimate::quadrature::{self, ThetaPhiGrid, ThetaPhiLevel};

mod plots;

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::format::{field, readout};
use crate::i18n::{Lang, Tr};

/// The largest n_θ of the convergence plot.
pub const PLOT_MAX_N_THETA: usize = 256;

/// The θφ lesson's state.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default)]
pub struct ThetaPhi {
    /// Cells in θ.
    pub n_theta: usize,
    /// Cells in φ.
    pub n_phi: usize,
    /// Sky radiance L₀, W m⁻² sr⁻¹.
    pub l0: f64,
    /// Colour the cells by L₀ cosθ dθ dφ, the contribution with sinθ forgotten.
    pub forget_sin: bool,
    #[serde(skip)]
    cache: Option<Cache>,
}

#[derive(Debug, Clone)]
struct Cache {
    key: (usize, usize, u64),
    l0: f64,
    grid: steradian::Result<ThetaPhiGrid>,
    naive: steradian::Result<ThetaPhiGrid>,
    levels: steradian::Result<Vec<ThetaPhiLevel>>,
}

impl Default for ThetaPhi {
    fn default() -> Self {
        Self {
            n_theta: 6,
            n_phi: 12,
            l0: 1.0,
            forget_sin: false,
            cache: None,
        }
    }
}

/// The colour of a value t ∈ [0, 1] (dark blue → yellow).
fn ramp(t: f64) -> Color32 {
    let t = t.clamp(0.0, 1.0) as f32;
    let a = [30.0, 40.0, 110.0];
    let m = [200.0, 70.0, 90.0];
    let b = [255.0, 230.0, 90.0];
    let (p, q, s) = if t < 0.5 {
        (a, m, 2.0 * t)
    } else {
        (m, b, 2.0 * t - 1.0)
    };
    let c = |k: usize| (p[k] + (q[k] - p[k]) * s) as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// The colour bar of the cells' contributions, 0 to `max`, at the right of `rect`.
fn draw_legend(
    painter: &egui::Painter,
    rect: egui::Rect,
    legend_w: f32,
    max: f64,
    text: Color32,
    forget_sin: bool,
    lang: Lang,
) {
    let font = egui::FontId::proportional(14.0);
    let x0 = rect.right() - legend_w + 10.0;
    let (y0, y1) = (rect.top() + 40.0, rect.bottom() - 60.0);
    let steps = 32;
    for k in 0..steps {
        let a = y1 - (y1 - y0) * k as f32 / steps as f32;
        let b = y1 - (y1 - y0) * (k + 1) as f32 / steps as f32;
        painter.rect_filled(
            egui::Rect::from_min_max(Pos2::new(x0, b), Pos2::new(x0 + 18.0, a)),
            0.0,
            ramp((f64::from(k) + 0.5) / f64::from(steps)),
        );
    }
    painter.text(
        Pos2::new(x0, y0 - 26.0),
        egui::Align2::LEFT_BOTTOM,
        format!(
            "{}, {}",
            if forget_sin {
                "L₀ cosθ dθ dφ"
            } else {
                "L₀ cosθ sinθ dθ dφ"
            },
            lang.unit("W/m²")
        ),
        egui::FontId::proportional(11.0),
        text,
    );
    painter.text(
        Pos2::new(x0, y0 - 6.0),
        egui::Align2::LEFT_BOTTOM,
        crate::format::number(max),
        font.clone(),
        text,
    );
    painter.text(
        Pos2::new(x0, y1 + 4.0),
        egui::Align2::LEFT_TOP,
        "0",
        font.clone(),
        text,
    );
}

impl ThetaPhi {
    fn refresh(&mut self) -> &Cache {
        let (nt, np, l0) = (self.n_theta, self.n_phi, self.l0);
        let key = (nt, np, l0.to_bits());
        if self.cache.as_ref().is_some_and(|c| c.key != key) {
            self.cache = None;
        }
        self.cache.get_or_insert_with(|| Cache {
            key,
            l0,
            grid: quadrature::theta_phi_cells(nt, np, l0, true),
            naive: quadrature::theta_phi_cells(nt, np, l0, false),
            levels: quadrature::theta_phi_convergence(l0, PLOT_MAX_N_THETA),
        })
    }

    /// The core's grid with sinθ for the current sliders.
    ///
    /// # Errors
    /// The core's error.
    pub fn grid(&mut self) -> steradian::Result<ThetaPhiGrid> {
        self.refresh().grid.clone()
    }

    /// The core's grid without sinθ for the current sliders.
    ///
    /// # Errors
    /// The core's error.
    pub fn naive_grid(&mut self) -> steradian::Result<ThetaPhiGrid> {
        self.refresh().naive.clone()
    }

    /// The top view of the hemisphere (orthographic, from the zenith: a point at (θ, φ)
    /// is drawn at radius sinθ), the cells coloured by their contribution.
    #[allow(clippy::too_many_lines)] // one picture: cells, grid lines, the picked cell, labels
    fn draw_hemisphere(&self, ui: &mut egui::Ui, cache: &Cache, cx: Cx) {
        let size = ui.available_size();
        let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let legend_w = 140.0;
        let font = egui::FontId::proportional(14.0);
        let text = ui.visuals().strong_text_color();
        // Room right of the disk for the picked cell's labels ("w = sinθ dφ"), so that
        // they do not run into the colour bar — unless the figure is so narrow that the
        // disk would shrink below a readable size.
        let radius_with = |label_w: f32| {
            (0.5 * (rect.width() - legend_w - label_w)).min(0.5 * rect.height()) - 24.0
        };
        let mut label_w = painter
            .layout_no_wrap("w = sinθ dφ".to_owned(), font.clone(), text)
            .size()
            .x
            + 12.0;
        if radius_with(label_w) < 40.0 {
            label_w = 0.0;
        }
        let centre = rect.center() - egui::vec2(0.5 * (legend_w + label_w), 0.0);
        let radius = radius_with(label_w);
        if radius < 10.0 {
            return;
        }
        let to_screen = |theta: f64, phi: f64| -> Pos2 {
            let r = theta.sin() * f64::from(radius);
            Pos2::new(
                centre.x + (r * phi.cos()) as f32,
                centre.y - (r * phi.sin()) as f32,
            )
        };
        let (nt, np) = (self.n_theta, self.n_phi);
        let dt = FRAC_PI_2 / nt as f64;
        let dp = TAU / np as f64;
        let grid = if self.forget_sin {
            cache.naive.as_ref().ok()
        } else {
            cache.grid.as_ref().ok()
        };
        let max = grid.map_or(0.0, |g| g.cells.iter().copied().fold(0.0, f64::max));
        // Cells as one mesh of small trapezoids (each cell split in φ so that every piece
        // is convex and the arcs look round).
        let sub = (96 / np).max(1);
        let mut mesh = egui::Mesh::default();
        for i in 0..nt {
            for j in 0..np {
                let colour = match grid {
                    Some(g) if cx.step >= 1 && max > 0.0 => ramp(g.cells[i * np + j] / max),
                    _ => ui.visuals().faint_bg_color,
                };
                let (t0, t1) = (i as f64 * dt, (i + 1) as f64 * dt);
                for k in 0..sub {
                    let p0 = (j as f64 + k as f64 / sub as f64) * dp;
                    let p1 = (j as f64 + (k + 1) as f64 / sub as f64) * dp;
                    let base = mesh.vertices.len() as u32;
                    for (t, p) in [(t0, p0), (t0, p1), (t1, p1), (t1, p0)] {
                        mesh.colored_vertex(to_screen(t, p), colour);
                    }
                    mesh.add_triangle(base, base + 1, base + 2);
                    mesh.add_triangle(base, base + 2, base + 3);
                }
            }
        }
        painter.add(egui::Shape::mesh(mesh));
        // Grid lines while the cells are large enough to see.
        let line = Stroke::new(1.0 * cx.line, ui.visuals().weak_text_color());
        if nt <= 48 && np <= 96 {
            for i in 0..=nt {
                let t = i as f64 * dt;
                let pts: Vec<Pos2> = (0..=180)
                    .map(|k| to_screen(t, f64::from(k) / 180.0 * TAU))
                    .collect();
                painter.add(egui::Shape::line(pts, line));
            }
            for j in 0..np {
                let p = j as f64 * dp;
                painter.line_segment([to_screen(0.0, p), to_screen(FRAC_PI_2, p)], line);
            }
        }
        // One cell picked out: its sides h = dθ along the meridian, w = sinθ dφ along
        // the parallel.
        let (ci, cj): (usize, usize) = (nt / 2, 0);
        let (t0, t1) = (ci as f64 * dt, (ci + 1) as f64 * dt);
        let (p0, p1) = (cj as f64 * dp, (cj + 1) as f64 * dp);
        let mut outline: Vec<Pos2> = Vec::new();
        for k in 0..=16 {
            outline.push(to_screen(t0, p0 + (p1 - p0) * f64::from(k) / 16.0));
        }
        for k in 0..=16 {
            outline.push(to_screen(t1, p1 - (p1 - p0) * f64::from(k) / 16.0));
        }
        outline.push(to_screen(t0, p0));
        let hl = Stroke::new(2.5 * cx.line, Color32::WHITE);
        painter.add(egui::Shape::line(outline, hl));
        painter.text(
            to_screen(0.5 * (t0 + t1), p0) + egui::vec2(6.0, 4.0),
            egui::Align2::LEFT_TOP,
            "h = dθ",
            font.clone(),
            text,
        );
        painter.text(
            to_screen(t1, 0.5 * (p0 + p1)) + egui::vec2(6.0, -4.0),
            egui::Align2::LEFT_BOTTOM,
            "w = sinθ dφ",
            font.clone(),
            text,
        );
        painter.circle_stroke(
            centre,
            radius,
            Stroke::new(1.5 * cx.line, ui.visuals().text_color()),
        );
        // The caption under the disk, wrapped to the space left of the colour bar and
        // kept inside the figure.
        let caption = painter.layout(
            cx.lang
                .tr(
                    "вид сверху: точка (θ, φ) на радиусе sinθ",
                    "top view: the point (θ, φ) at radius sinθ",
                )
                .to_owned(),
            font.clone(),
            ui.visuals().weak_text_color(),
            (rect.width() - legend_w).max(60.0),
        );
        let left = (centre.x - 0.5 * caption.size().x)
            .min(rect.right() - legend_w - caption.size().x)
            .max(rect.left());
        painter.galley(
            Pos2::new(left, centre.y + radius + 6.0),
            caption,
            ui.visuals().weak_text_color(),
        );
        if cx.step >= 1 && max > 0.0 {
            draw_legend(
                &painter,
                rect,
                legend_w,
                max,
                ui.visuals().strong_text_color(),
                self.forget_sin,
                cx.lang,
            );
        }
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "theta_phi",
    title: Tr::new(
        "Сферические координаты и E = πL₀",
        "Spherical coordinates and E = πL₀",
    ),
    figure: Tr::new(
        "Полусфера из площадок рис. 5 (dω = sinθ dθ dφ); равномерное небо",
        "The hemisphere in Fig. 5's patches (dω = sinθ dθ dφ); a uniform sky",
    ),
    formula: "E = ∫∫ L_0 cosθ sinθ dθ dφ = π L_0;   0 ≤ θ ≤ π/2,  0 ≤ φ ≤ 2π",
    text: Tr::new(
        "Полусфера разрезана на n_θ × n_φ ячеек. Ячейка — площадка со сторонами h = dθ и \
             w = sinθ dφ, её телесный угол dω = sinθ dθ dφ. Равномерное небо яркости L₀ \
             даёт в ячейке L₀ cosθ sinθ dθ dφ, а сумма всех ячеек стремится к π L₀. Если \
             забыть sinθ, сумма стремится к 2π L₀ — вдвое больше. На виде сверху площадь \
             ячейки равна cosθ dω: она пропорциональна её вкладу.",
        "The hemisphere cut into n_θ × n_φ cells. A cell is a patch with sides h = dθ and \
             w = sinθ dφ, its solid angle dω = sinθ dθ dφ. A uniform sky of radiance L₀ \
             gives L₀ cosθ sinθ dθ dφ in a cell, and the sum over the cells tends to π L₀. \
             With sinθ forgotten the sum tends to 2π L₀, twice too much. In the top view a \
             cell's area is cosθ dω: proportional to its contribution.",
    ),
    steps: &[
        Tr::new(
            "Сетка (θ, φ): стороны h = dθ, w = sinθ dφ",
            "The (θ, φ) grid: sides h = dθ, w = sinθ dφ",
        ),
        Tr::new(
            "Вклад ячейки L₀ cosθ sinθ dθ dφ (цвет)",
            "A cell's contribution L₀ cosθ sinθ dθ dφ (colour)",
        ),
        Tr::new(
            "Сумма стремится к π L₀; ошибка против числа ячеек",
            "The sum tends to π L₀; the error against the number of cells",
        ),
        Tr::new(
            "Без sinθ: предел 2π L₀, а не π L₀",
            "Without sinθ: the limit is 2π L₀, not π L₀",
        ),
    ],
};

impl Lesson for ThetaPhi {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        self.refresh();
        let Some(cache) = self.cache.take() else {
            return;
        };
        if cx.step >= 2 {
            let h = ui.available_height();
            let w = ui.available_width();
            // The top view takes 55 % of the height, less on a short screen, so that the
            // charts below keep room for their legends, axes and curves (about 230 points).
            let top = (0.55 * h).min(h - 230.0).max(0.35 * h);
            ui.allocate_ui(egui::vec2(w, top), |ui| {
                self.draw_hemisphere(ui, &cache, cx);
            });
            Self::plot(ui, &cache, cx);
        } else {
            self.draw_hemisphere(ui, &cache, cx);
        }
        self.cache = Some(cache);
    }

    /// The error and sums charts once step 3 shows them.
    fn charts(&self, lang: crate::i18n::Lang, step: usize) -> Vec<crate::svg::Chart> {
        if step >= 2 {
            let mut charts = self.error_chart(lang);
            charts.extend(self.sums_chart(lang, step));
            charts
        } else {
            Vec::new()
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let (grid, naive) = {
            let c = self.refresh();
            (c.grid.clone(), c.naive.clone())
        };
        readout(
            ui,
            lang.tr("Σ ячеек", "Σ of the cells"),
            &field(&grid, |g| g.sum),
            "W/m²",
        );
        readout(ui, "π L₀", &field(&grid, |g| g.exact), "W/m²");
        readout(
            ui,
            lang.tr("ошибка", "error"),
            &field(&grid, |g| g.error),
            "W/m²",
        );
        readout(
            ui,
            lang.tr("аналитически πL₀·Δθ/sinΔθ", "closed form πL₀·Δθ/sinΔθ"),
            &quadrature::theta_phi_midpoint_closed_form(self.n_theta, self.l0),
            "W/m²",
        );
        if cx.step >= 3 {
            ui.separator();
            readout(
                ui,
                lang.tr("Σ без sinθ", "Σ without sinθ"),
                &field(&naive, |g| g.sum),
                "W/m²",
            );
            readout(
                ui,
                lang.tr(
                    "аналитически πL₀·Δθ/sin(Δθ/2)",
                    "closed form πL₀·Δθ/sin(Δθ/2)",
                ),
                &quadrature::theta_phi_naive_closed_form(self.n_theta, self.l0),
                "W/m²",
            );
            readout(
                ui,
                lang.tr("предел без sinθ 2π L₀", "limit without sinθ 2π L₀"),
                &Ok(quadrature::theta_phi_naive_limit(self.l0)),
                "W/m²",
            );
        }
        ui.separator();
        ui.add(egui::Slider::new(&mut self.n_theta, 1..=64).text("n_θ"));
        ui.add(egui::Slider::new(&mut self.n_phi, 1..=128).text("n_φ"));
        ui.add(egui::Slider::new(&mut self.l0, 0.1..=10.0).text("L₀"));
        ui.checkbox(
            &mut self.forget_sin,
            lang.tr(
                "цвет без sinθ: L₀ cosθ dθ dφ",
                "colour without sinθ: L₀ cosθ dθ dφ",
            ),
        );
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
}
