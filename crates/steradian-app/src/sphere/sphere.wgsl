// The unit-sphere view. One full-viewport triangle; every pixel casts the camera ray
// against the translucent sphere (radius rs, centre P), the emitter shape and the
// receiver's tangent plane, and for each sphere point x casts the ray from P through x
// against the shape: the radial projection is filled exactly, per pixel.
// WebGL2-safe: uniforms only (no storage buffers), every member a vec4 (16-byte aligned).

struct Uniforms {
    eye: vec4<f32>,        // xyz camera position; w = 1 perspective, 0 orthographic
    right: vec4<f32>,      // xyz; w = horizontal half-extent (tan(fov/2)·aspect or half width)
    up: vec4<f32>,         // xyz; w = vertical half-extent
    fwd: vec4<f32>,        // xyz; w = pixel size in world units at the target (grid width)
    center: vec4<f32>,     // xyz P; w = sphere radius rs
    recv_n: vec4<f32>,     // xyz receiver normal; w = 1 to draw the tangent plane
    shape_a: vec4<f32>,    // kind (0 none, 1 polygon, 2 disk, 3 sphere), vertex count, radius, draw shape
    shape_c: vec4<f32>,    // disk/sphere centre
    shape_n: vec4<f32>,    // planar normal
    fill: vec4<f32>,       // mode (0 none, 1 projection, 2 cone, 3 theta-phi patch), a, b, c
    fill2: vec4<f32>,      // cone axis / (phi0, phi1)
    opts: vec4<f32>,       // grid on, test palette, viewport width px, viewport height px
    fill_color: vec4<f32>,
    shape_color: vec4<f32>,
    sphere_color: vec4<f32>,
    grid_color: vec4<f32>,
    verts: array<vec4<f32>, 64>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct VsOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) ndc: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> VsOut {
    // A triangle that covers the viewport.
    let x = f32((i << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(i & 2u) * 2.0 - 1.0;
    var o: VsOut;
    o.pos = vec4<f32>(x, y, 0.0, 1.0);
    o.ndc = vec2<f32>(x, y);
    return o;
}

const PI: f32 = 3.14159265;
const NO_HIT: f32 = 1e30;

// Distance along the ray o + t d (t > 0) to the shape, or NO_HIT.
fn hit_shape(o: vec3<f32>, d: vec3<f32>) -> f32 {
    let kind = i32(u.shape_a.x);
    if kind == 1 || kind == 2 {
        let n = u.shape_n.xyz;
        let den = dot(d, n);
        if abs(den) < 1e-9 {
            return NO_HIT;
        }
        var c = u.shape_c.xyz;
        if kind == 1 {
            c = u.verts[0].xyz;
        }
        let t = dot(c - o, n) / den;
        if t <= 0.0 {
            return NO_HIT;
        }
        let h = o + t * d;
        if kind == 2 {
            if length(h - c) <= u.shape_a.z {
                return t;
            }
            return NO_HIT;
        }
        let count = i32(u.shape_a.y);
        for (var i = 0; i < count; i = i + 1) {
            let a = u.verts[i].xyz;
            let b = u.verts[(i + 1) % count].xyz;
            if dot(cross(b - a, h - a), n) < 0.0 {
                return NO_HIT;
            }
        }
        return t;
    }
    if kind == 3 {
        let oc = o - u.shape_c.xyz;
        let b = dot(oc, d);
        let c = dot(oc, oc) - u.shape_a.z * u.shape_a.z;
        let disc = b * b - c;
        if disc < 0.0 {
            return NO_HIT;
        }
        let s = sqrt(disc);
        let t0 = -b - s;
        if t0 > 0.0 {
            return t0;
        }
        let t1 = -b + s;
        if t1 > 0.0 {
            return t1;
        }
    }
    return NO_HIT;
}

// Whether the direction d (unit) from P belongs to the filled region.
fn in_fill(d: vec3<f32>) -> bool {
    let mode = i32(u.fill.x);
    if mode == 1 {
        return hit_shape(u.center.xyz, d) < NO_HIT;
    }
    if mode == 2 {
        return dot(d, u.fill2.xyz) >= u.fill.y;
    }
    if mode == 3 {
        let th = acos(clamp(d.z, -1.0, 1.0));
        var ph = atan2(d.y, d.x);
        if ph < u.fill2.x {
            ph = ph + 2.0 * PI;
        }
        return th >= u.fill.y && th <= u.fill.z && ph >= u.fill2.x && ph <= u.fill2.y;
    }
    return false;
}

fn over(acc: vec4<f32>, c: vec4<f32>) -> vec4<f32> {
    // Front-to-back compositing of a straight-alpha colour under the premultiplied acc.
    let a = c.a * (1.0 - acc.a);
    return vec4<f32>(acc.rgb + c.rgb * a, acc.a + a);
}

fn sphere_color(x: vec3<f32>) -> vec4<f32> {
    let d = normalize(x - u.center.xyz);
    if in_fill(d) {
        return u.fill_color;
    }
    if u.opts.y > 0.5 {
        return u.sphere_color;
    }
    if u.opts.x > 0.5 {
        // Latitude / longitude lines every 15 degrees, about one pixel wide.
        let step = PI / 12.0;
        let w = max(u.fwd.w / max(u.center.w, 1e-6), 0.002) * 0.9;
        let th = acos(clamp(d.z, -1.0, 1.0));
        let ph = atan2(d.y, d.x) + PI;
        let dt = abs(th - round(th / step) * step);
        let dp = abs(ph - round(ph / step) * step) * sin(th);
        if dt < w || dp < w {
            return u.grid_color;
        }
    }
    return u.sphere_color;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    var o: vec3<f32>;
    var d: vec3<f32>;
    let sx = in.ndc.x * u.right.w;
    let sy = in.ndc.y * u.up.w;
    if u.eye.w > 0.5 {
        o = u.eye.xyz;
        d = normalize(u.fwd.xyz + sx * u.right.xyz + sy * u.up.xyz);
    } else {
        o = u.eye.xyz + sx * u.right.xyz + sy * u.up.xyz;
        d = u.fwd.xyz;
    }
    let test = u.opts.y > 0.5;

    // Layers along the ray: sphere front, sphere back, shape, tangent plane.
    var ts = array<f32, 4>(NO_HIT, NO_HIT, NO_HIT, NO_HIT);
    var cs = array<vec4<f32>, 4>(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));

    let oc = o - u.center.xyz;
    let b = dot(oc, d);
    let c = dot(oc, oc) - u.center.w * u.center.w;
    let disc = b * b - c;
    if disc >= 0.0 {
        let s = sqrt(disc);
        let t0 = -b - s;
        let t1 = -b + s;
        if t0 > 0.0 {
            ts[0] = t0;
            cs[0] = sphere_color(o + t0 * d);
        }
        if t1 > 0.0 && !test {
            ts[1] = t1;
            cs[1] = sphere_color(o + t1 * d);
        }
    }
    if u.shape_a.w > 0.5 && !test {
        let t = hit_shape(o, d);
        if t < NO_HIT {
            ts[2] = t;
            var col = u.shape_color;
            if i32(u.fill.x) == 2 {
                // The footprint of the cone of directions on the shape.
                let h = o + t * d;
                if dot(normalize(h - u.center.xyz), u.fill2.xyz) >= u.fill.y {
                    col = vec4<f32>(u.fill_color.rgb, 0.95);
                }
            }
            cs[2] = col;
        }
    }
    if u.recv_n.w > 0.5 && !test {
        let n = u.recv_n.xyz;
        let den = dot(d, n);
        if abs(den) > 1e-6 {
            let t = dot(u.center.xyz - o, n) / den;
            let h = o + t * d;
            if t > 0.0 && length(h - u.center.xyz) < 1.5 * u.center.w {
                ts[3] = t;
                cs[3] = vec4<f32>(0.55, 0.75, 0.55, 0.25);
            }
        }
    }

    // Sort the four layers by distance (tiny fixed-size sort) and composite front to back.
    for (var i = 0; i < 4; i = i + 1) {
        for (var j = 0; j < 3 - i; j = j + 1) {
            if ts[j] > ts[j + 1] {
                let tt = ts[j];
                ts[j] = ts[j + 1];
                ts[j + 1] = tt;
                let cc = cs[j];
                cs[j] = cs[j + 1];
                cs[j + 1] = cc;
            }
        }
    }
    var acc = vec4<f32>(0.0);
    for (var i = 0; i < 4; i = i + 1) {
        if ts[i] < NO_HIT {
            acc = over(acc, cs[i]);
        }
    }
    return acc;
}

// ---- Sample points: one instanced screen-aligned quad per point. ----

struct PointIn {
    @location(0) pos: vec4<f32>,   // xyz world position, w = radius in pixels
    @location(1) color: vec4<f32>,
};

struct PointOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) corner: vec2<f32>,
};

@vertex
fn vs_point(@builtin(vertex_index) i: u32, p: PointIn) -> PointOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0)
    );
    let k = corners[i];
    let v = p.pos.xyz - u.eye.xyz;
    var x: f32;
    var y: f32;
    var z = dot(v, u.fwd.xyz);
    if u.eye.w > 0.5 {
        x = dot(v, u.right.xyz) / (max(z, 1e-4) * u.right.w);
        y = dot(v, u.up.xyz) / (max(z, 1e-4) * u.up.w);
    } else {
        x = dot(v, u.right.xyz) / u.right.w;
        y = dot(v, u.up.xyz) / u.up.w;
    }
    let px = vec2<f32>(2.0 / max(u.opts.z, 1.0), 2.0 / max(u.opts.w, 1.0)) * p.pos.w;
    var o: PointOut;
    var depth = 0.5;
    if z <= 0.0 {
        depth = 2.0; // behind the camera: clipped
    }
    o.pos = vec4<f32>(x + k.x * px.x, y + k.y * px.y, depth, 1.0);
    o.color = p.color;
    o.corner = k;
    return o;
}

@fragment
fn fs_point(in: PointOut) -> @location(0) vec4<f32> {
    if dot(in.corner, in.corner) > 1.0 {
        discard;
    }
    return vec4<f32>(in.color.rgb * in.color.a, in.color.a);
}
