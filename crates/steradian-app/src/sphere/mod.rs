//! The unit-sphere view: an orbit camera and a wgpu paint callback (egui's
//! `custom3d_wgpu` pattern) that draws the translucent sphere centred at P with its
//! latitude/longitude lines, the emitter shape in space, the exact radial projection of
//! the shape onto the sphere (per pixel, in the fragment shader), the receiver's tangent
//! plane and instanced sample points. Lines (rays, normals, outlines) are drawn over it
//! with egui's painter through [`Projector`].
//!
//! Only view transforms happen here (f32 on the GPU); every number shown comes from the core.

use std::sync::Arc;

use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::geometry::Shape;

/// Most vertices of a polygon the shader takes.
pub const MAX_VERTICES: usize = 8;

/// Most sample points drawn at once.
pub const MAX_POINTS: usize = 100_000;

/// An orbit camera around the view's target (the point P).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Camera {
    /// Azimuth of the eye around +Z, radians.
    pub yaw: f64,
    /// Elevation of the eye above the XY plane, radians.
    pub pitch: f64,
    /// Distance of the eye from the target.
    pub distance: f64,
    /// Vertical field of view, radians (perspective).
    pub fov: f64,
    /// Orthographic projection (used by tests and for symmetric views).
    pub orthographic: bool,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            yaw: -0.9,
            pitch: 0.45,
            distance: 6.0,
            fov: 0.6,
            orthographic: false,
        }
    }
}

impl Camera {
    /// Applies the drag (rotate), scroll / pinch (zoom) and double-click (reset) of a response.
    pub fn handle(&mut self, ui: &egui::Ui, response: &egui::Response) {
        if response.double_clicked() {
            let ortho = self.orthographic;
            *self = Self::default();
            self.orthographic = ortho;
            return;
        }
        if response.dragged() {
            let d = response.drag_delta();
            self.yaw -= f64::from(d.x) * 0.01;
            self.pitch = (self.pitch + f64::from(d.y) * 0.01).clamp(-1.5, 1.5);
        }
        if response.hovered() {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            let mut factor = (-f64::from(scroll) * 0.002).exp();
            if (zoom - 1.0).abs() > f32::EPSILON {
                factor /= f64::from(zoom);
            }
            self.distance = (self.distance * factor).clamp(1.2, 60.0);
        }
    }

    /// The eye's orthonormal basis (eye, right, up, forward) around `target`.
    #[must_use]
    pub fn basis(&self, target: DVec3) -> (DVec3, DVec3, DVec3, DVec3) {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let eye = target + self.distance * DVec3::new(cp * cy, cp * sy, sp);
        let fwd = (target - eye).normalize_or(DVec3::NEG_Z);
        let right = fwd.cross(DVec3::Z).normalize_or(DVec3::X);
        let up = right.cross(fwd);
        (eye, right, up, fwd)
    }
}

/// The region filled on the sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fill {
    /// Nothing filled.
    None,
    /// The radial projection of the shape (directions from P that hit it).
    Projection,
    /// A cone of directions: unit axis and cosine of the half-angle.
    Cone {
        /// Unit axis.
        axis: DVec3,
        /// cos of the half-angle.
        cos_half: f64,
    },
    /// θ in [θ₀, θ₁], φ in [φ₀, φ₁] about +Z at P, radians.
    ThetaPhi {
        /// θ₀.
        theta0: f64,
        /// θ₁.
        theta1: f64,
        /// φ₀.
        phi0: f64,
        /// φ₁.
        phi1: f64,
    },
}

/// One sample point: position and colour (straight alpha), radius in pixels.
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct PointInstance {
    /// xyz world position, w = radius in pixels.
    pub pos: [f32; 4],
    /// RGBA, 0..1.
    pub color: [f32; 4],
}

impl PointInstance {
    /// A point at `p` of `radius_px` pixels in `color`.
    #[must_use]
    pub fn new(p: DVec3, radius_px: f32, color: egui::Rgba) -> Self {
        let v = p.as_vec3();
        Self {
            pos: [v.x, v.y, v.z, radius_px],
            color: color.to_array(),
        }
    }
}

/// A set of sample points with an identity: the GPU buffer is refilled only when `id` changes.
#[derive(Debug, Clone)]
pub struct PointSet {
    /// Identity of the contents (change it when the points change).
    pub id: u64,
    /// The points (at most [`MAX_POINTS`] are drawn).
    pub points: Arc<Vec<PointInstance>>,
}

/// What the sphere view draws.
#[derive(Debug, Clone)]
pub struct SphereScene {
    /// The centre P of the sphere (the receiver point).
    pub center: DVec3,
    /// The sphere's radius (1 for the unit sphere).
    pub radius: f64,
    /// The receiver normal, when the tangent plane (horizon) is drawn.
    pub horizon: Option<DVec3>,
    /// The emitter shape.
    pub shape: Option<Shape>,
    /// Whether the shape itself is drawn in space.
    pub draw_shape: bool,
    /// The filled region on the sphere.
    pub fill: Fill,
    /// Latitude / longitude lines.
    pub grid: bool,
    /// Flat opaque colours (sphere blue, fill red, nothing else) for pixel-counting tests.
    pub test_palette: bool,
    /// Sample points.
    pub points: Option<PointSet>,
    /// The point the camera orbits (the centre P when `None`).
    pub focus: Option<DVec3>,
}

impl Default for SphereScene {
    fn default() -> Self {
        Self {
            center: DVec3::ZERO,
            radius: 1.0,
            horizon: None,
            shape: None,
            draw_shape: true,
            fill: Fill::Projection,
            grid: true,
            test_palette: false,
            points: None,
            focus: None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
struct Uniforms {
    eye: [f32; 4],
    right: [f32; 4],
    up: [f32; 4],
    fwd: [f32; 4],
    center: [f32; 4],
    recv_n: [f32; 4],
    shape_a: [f32; 4],
    shape_c: [f32; 4],
    shape_n: [f32; 4],
    fill: [f32; 4],
    fill2: [f32; 4],
    opts: [f32; 4],
    fill_color: [f32; 4],
    shape_color: [f32; 4],
    sphere_color: [f32; 4],
    grid_color: [f32; 4],
    verts: [[f32; 4]; MAX_VERTICES],
}

fn v4(v: DVec3, w: f32) -> [f32; 4] {
    let f = v.as_vec3();
    [f.x, f.y, f.z, w]
}

/// Maps world points to screen points for the current frame of a view (the same
/// projection the shader uses).
#[derive(Debug, Clone, Copy)]
pub struct Projector {
    /// The view's rectangle on screen, points.
    pub rect: egui::Rect,
    eye: DVec3,
    right: DVec3,
    up: DVec3,
    fwd: DVec3,
    half_w: f64,
    half_h: f64,
    perspective: bool,
}

impl Projector {
    fn new(camera: &Camera, target: DVec3, rect: egui::Rect) -> Self {
        let (eye, right, up, fwd) = camera.basis(target);
        let aspect = f64::from(rect.width().max(1.0)) / f64::from(rect.height().max(1.0));
        let (half_w, half_h) = if camera.orthographic {
            let h = camera.distance * (camera.fov * 0.5).tan();
            (h * aspect, h)
        } else {
            let h = (camera.fov * 0.5).tan();
            (h * aspect, h)
        };
        Self {
            rect,
            eye,
            right,
            up,
            fwd,
            half_w,
            half_h,
            perspective: !camera.orthographic,
        }
    }

    /// The screen position of a world point, or `None` behind the eye.
    #[must_use]
    pub fn project(&self, p: DVec3) -> Option<egui::Pos2> {
        let v = p - self.eye;
        let z = v.dot(self.fwd);
        let (x, y) = if self.perspective {
            if z <= 1e-6 {
                return None;
            }
            (
                v.dot(self.right) / (z * self.half_w),
                v.dot(self.up) / (z * self.half_h),
            )
        } else {
            (
                v.dot(self.right) / self.half_w,
                v.dot(self.up) / self.half_h,
            )
        };
        let c = self.rect.center();
        Some(egui::pos2(
            c.x + (x as f32) * self.rect.width() * 0.5,
            c.y - (y as f32) * self.rect.height() * 0.5,
        ))
    }

    /// Draws a world-space segment.
    pub fn line(&self, painter: &egui::Painter, a: DVec3, b: DVec3, stroke: egui::Stroke) {
        if let (Some(p), Some(q)) = (self.project(a), self.project(b)) {
            painter.line_segment([p, q], stroke);
        }
    }

    /// Draws a world-space polyline.
    pub fn polyline(&self, painter: &egui::Painter, pts: &[DVec3], stroke: egui::Stroke) {
        let v: Vec<egui::Pos2> = pts.iter().filter_map(|p| self.project(*p)).collect();
        if v.len() >= 2 {
            painter.add(egui::Shape::line(v, stroke));
        }
    }

    /// Writes a label at a world point.
    pub fn text(&self, painter: &egui::Painter, p: DVec3, text: &str, color: egui::Color32) {
        if let Some(s) = self.project(p) {
            painter.text(
                s,
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::proportional(16.0),
                color,
            );
        }
    }
}

/// GPU resources of the view, kept in egui-wgpu's `callback_resources`.
struct Resources {
    pipeline: wgpu::RenderPipeline,
    point_pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    points: wgpu::Buffer,
    points_id: Option<u64>,
    points_len: u32,
}

/// Creates the pipelines and buffers and stores them in the renderer (once per render state).
#[allow(clippy::too_many_lines)] // two pipeline descriptors spelled out
pub fn install(render_state: &egui_wgpu::RenderState) {
    let device = &render_state.device;
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("steradian sphere"),
        source: wgpu::ShaderSource::Wgsl(include_str!("sphere.wgsl").into()),
    });
    let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("steradian sphere"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<Uniforms>() as u64),
            },
            count: None,
        }],
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("steradian sphere"),
        bind_group_layouts: &[Some(&bgl)],
        immediate_size: 0,
    });
    let target = Some(wgpu::ColorTargetState {
        format: render_state.target_format,
        blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
        write_mask: wgpu::ColorWrites::ALL,
    });
    let targets = [target];
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("steradian sphere"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    });
    let attributes = wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4];
    let point_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("steradian points"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_point"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<PointInstance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &attributes,
            })],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_point"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    });
    let uniform = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("steradian sphere uniforms"),
        size: std::mem::size_of::<Uniforms>() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("steradian sphere"),
        layout: &bgl,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: uniform.as_entire_binding(),
        }],
    });
    let points = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("steradian points"),
        size: (std::mem::size_of::<PointInstance>() * 1024) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(Resources {
            pipeline,
            point_pipeline,
            uniform,
            bind_group,
            points,
            points_id: None,
            points_len: 0,
        });
}

struct Callback {
    uniforms: Uniforms,
    points: Option<PointSet>,
}

impl egui_wgpu::CallbackTrait for Callback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<Resources>() else {
            return Vec::new();
        };
        queue.write_buffer(&res.uniform, 0, bytemuck::bytes_of(&self.uniforms));
        match &self.points {
            None => res.points_len = 0,
            Some(set) if res.points_id != Some(set.id) => {
                let pts = &set.points[..set.points.len().min(MAX_POINTS)];
                let bytes: &[u8] = bytemuck::cast_slice(pts);
                if bytes.len() as u64 > res.points.size() {
                    res.points = device.create_buffer(&wgpu::BufferDescriptor {
                        label: Some("steradian points"),
                        size: (bytes.len() as u64).next_power_of_two(),
                        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                        mapped_at_creation: false,
                    });
                }
                queue.write_buffer(&res.points, 0, bytes);
                res.points_id = Some(set.id);
                res.points_len = pts.len() as u32;
            }
            Some(_) => {}
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(res) = resources.get::<Resources>() else {
            return;
        };
        pass.set_pipeline(&res.pipeline);
        pass.set_bind_group(0, &res.bind_group, &[]);
        pass.draw(0..3, 0..1);
        if self.points.is_some() && res.points_len > 0 {
            pass.set_pipeline(&res.point_pipeline);
            pass.set_bind_group(0, &res.bind_group, &[]);
            pass.set_vertex_buffer(0, res.points.slice(..));
            pass.draw(0..6, 0..res.points_len);
        }
    }
}

fn straight(c: egui::Color32, alpha: f32) -> [f32; 4] {
    let [r, g, b, _] = c.to_normalized_gamma_f32();
    [r, g, b, alpha]
}

fn uniforms(
    scene: &SphereScene,
    camera: &Camera,
    proj: &Projector,
    rect: egui::Rect,
    ppp: f32,
) -> Uniforms {
    let dist = if camera.orthographic {
        1.0
    } else {
        (proj.eye - scene.center).length()
    };
    // Size of one pixel in world units at the target (for the grid line width).
    let px = (2.0 * proj.half_h * dist) / f64::from(rect.height().max(1.0) * ppp);
    let mut shape_a = [0.0; 4];
    let mut shape_c = [0.0; 4];
    let mut shape_n = [0.0, 0.0, 1.0, 0.0];
    let mut verts = [[0.0; 4]; MAX_VERTICES];
    if let Some(shape) = &scene.shape {
        let draw = if scene.draw_shape { 1.0 } else { 0.0 };
        match shape {
            Shape::Disk(d) => {
                shape_a = [2.0, 0.0, d.radius() as f32, draw];
                shape_c = v4(d.center(), 0.0);
                shape_n = v4(d.normal(), 0.0);
            }
            Shape::Sphere(s) => {
                shape_a = [3.0, 0.0, s.radius() as f32, draw];
                shape_c = v4(s.center(), 0.0);
            }
            other => {
                let vs = other.polygon_vertices().unwrap_or_default();
                let n = vs.len().min(MAX_VERTICES);
                for (slot, v) in verts.iter_mut().zip(vs.iter()) {
                    *slot = v4(*v, 0.0);
                }
                shape_a = [1.0, n as f32, 0.0, draw];
                shape_n = v4(other.normal().unwrap_or(DVec3::Z), 0.0);
            }
        }
    }
    let (fill, fill2) = match scene.fill {
        Fill::None => ([0.0; 4], [0.0; 4]),
        Fill::Projection => ([1.0, 0.0, 0.0, 0.0], [0.0; 4]),
        Fill::Cone { axis, cos_half } => ([2.0, cos_half as f32, 0.0, 0.0], v4(axis, 0.0)),
        Fill::ThetaPhi {
            theta0,
            theta1,
            phi0,
            phi1,
        } => (
            [3.0, theta0 as f32, theta1 as f32, 0.0],
            [phi0 as f32, phi1 as f32, 0.0, 0.0],
        ),
    };
    let test = scene.test_palette;
    let (fill_color, sphere_color, grid_color) = if test {
        (
            [1.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 1.0, 1.0],
            [0.0, 0.0, 1.0, 1.0],
        )
    } else {
        (
            straight(egui::Color32::from_rgb(255, 140, 30), 0.85),
            straight(egui::Color32::from_rgb(120, 160, 220), 0.16),
            straight(egui::Color32::from_rgb(200, 215, 240), 0.55),
        )
    };
    Uniforms {
        eye: v4(proj.eye, if camera.orthographic { 0.0 } else { 1.0 }),
        right: v4(proj.right, proj.half_w as f32),
        up: v4(proj.up, proj.half_h as f32),
        fwd: v4(proj.fwd, px as f32),
        center: v4(scene.center, scene.radius as f32),
        recv_n: match scene.horizon {
            Some(n) => v4(n, 1.0),
            None => [0.0, 0.0, 1.0, 0.0],
        },
        shape_a,
        shape_c,
        shape_n,
        fill,
        fill2,
        opts: [
            if scene.grid { 1.0 } else { 0.0 },
            if test { 1.0 } else { 0.0 },
            rect.width() * ppp,
            rect.height() * ppp,
        ],
        fill_color,
        shape_color: straight(egui::Color32::from_rgb(250, 230, 120), 0.45),
        sphere_color,
        grid_color,
        verts,
    }
}

/// Shows the sphere view in `size` (the whole available space when `None`), applies the
/// camera controls, and returns the response and the projector for overlay lines.
/// With `gpu = false` (no wgpu renderer) only the overlay is drawn, with a note.
pub fn show(
    ui: &mut egui::Ui,
    camera: &mut Camera,
    scene: &SphereScene,
    gpu: bool,
    size: Option<egui::Vec2>,
) -> (egui::Response, Projector) {
    let size = size.unwrap_or_else(|| ui.available_size());
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
    camera.handle(ui, &response);
    let proj = Projector::new(camera, scene.focus.unwrap_or(scene.center), rect);
    if gpu {
        let ppp = ui.ctx().pixels_per_point();
        let cb = Callback {
            uniforms: uniforms(scene, camera, &proj, rect, ppp),
            points: scene.points.clone(),
        };
        ui.painter()
            .add(egui_wgpu::Callback::new_paint_callback(rect, cb));
    } else {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "wgpu renderer unavailable: 3-D view off",
            egui::FontId::proportional(14.0),
            ui.visuals().weak_text_color(),
        );
    }
    (response, proj)
}

/// Points on the outline of a shape as seen from `from` (for drawing rays and edges):
/// a polygon's vertices, a disk's rim, a sphere's tangent circle; closed (first repeated).
#[must_use]
pub fn outline(shape: &Shape, from: DVec3, n: usize) -> Vec<DVec3> {
    let ring = |c: DVec3, normal: DVec3, r: f64| -> Vec<DVec3> {
        let (u, v) = normal.any_orthonormal_pair();
        (0..=n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                c + r * (a.cos() * u + a.sin() * v)
            })
            .collect()
    };
    match shape {
        Shape::Disk(d) => ring(d.center(), d.normal(), d.radius()),
        Shape::Sphere(s) => {
            let to = s.center() - from;
            let d = to.length();
            let r = s.radius();
            if d <= r {
                return Vec::new();
            }
            let w = to / d;
            let k = r / d;
            ring(s.center() - r * k * w, w, r * (1.0 - k * k).max(0.0).sqrt())
        }
        other => {
            let mut v = other.polygon_vertices().unwrap_or_default();
            if let Some(f) = v.first().copied() {
                v.push(f);
            }
            v
        }
    }
}

/// Draws rays from `from` to every `every`-th outline point and the outline itself.
pub fn draw_rays(
    proj: &Projector,
    painter: &egui::Painter,
    from: DVec3,
    outline: &[DVec3],
    every: usize,
    color: egui::Color32,
) {
    for q in outline.iter().step_by(every.max(1)) {
        proj.line(painter, from, *q, egui::Stroke::new(1.0, color));
    }
    proj.polyline(painter, outline, egui::Stroke::new(2.0, color));
}

/// A fixed demonstration set of `n` points spread evenly over the sphere of radius
/// `radius` about `center` (a golden-angle spiral; drawing only, no estimate uses it).
#[must_use]
pub fn demo_points(n: usize, center: DVec3, radius: f64, color: egui::Color32) -> PointSet {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let rgba = egui::Rgba::from(color);
    let pts = (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let a = golden * i as f64;
            PointInstance::new(
                center + radius * DVec3::new(r * a.cos(), r * a.sin(), z),
                1.5,
                rgba,
            )
        })
        .collect();
    PointSet {
        id: demo_points_id(n, center, radius),
        points: Arc::new(pts),
    }
}

/// The identity [`demo_points`] gives its set (to tell whether a cached set is current).
#[must_use]
pub fn demo_points_id(n: usize, center: DVec3, radius: f64) -> u64 {
    n as u64
        ^ center.x.to_bits()
        ^ center.y.to_bits().rotate_left(21)
        ^ center.z.to_bits().rotate_left(42)
        ^ radius.to_bits().rotate_left(7)
}

/// A representative point of a shape (its centre or first vertex), for aiming the camera.
#[must_use]
pub fn anchor(shape: &Shape) -> DVec3 {
    match shape {
        Shape::Disk(d) => d.center(),
        Shape::Sphere(s) => s.center(),
        other => {
            let v = other.polygon_vertices().unwrap_or_default();
            v.iter().copied().sum::<DVec3>() / (v.len().max(1) as f64)
        }
    }
}
