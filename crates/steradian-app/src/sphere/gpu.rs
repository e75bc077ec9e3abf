//! The sphere view's GPU side (egui's `custom3d_wgpu` pattern): the pipelines and buffers
//! kept in the renderer, the uniforms of a frame, and the paint callback that writes them
//! and draws the sphere, the shape, its projection and the instanced sample points.

use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use glam::DVec3;
use steradian::geometry::Shape;

use super::{
    Camera, Fill, MAX_POINTS, MAX_VERTICES, PointInstance, PointSet, Projector, SphereScene,
};

#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(super) struct Uniforms {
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

pub(super) struct Callback {
    pub(super) uniforms: Uniforms,
    pub(super) points: Option<PointSet>,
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

pub(super) fn uniforms(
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
                // A polygon the shader cannot take is not drawn at all (never cut to
                // fewer vertices); `show` says so on the view.
                if vs.len() <= MAX_VERTICES {
                    for (slot, v) in verts.iter_mut().zip(vs.iter()) {
                        *slot = v4(*v, 0.0);
                    }
                    shape_a = [1.0, vs.len() as f32, 0.0, draw];
                    shape_n = v4(other.normal().unwrap_or(DVec3::Z), 0.0);
                }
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
