#include "app/blender_export.h"

namespace shutter {

// The part of every exported script that does not depend on the scene: it builds what SCENE
// describes with Blender's Python API (3.4), then renders when asked.
const char* blender_scene_builder() {
  return R"py(
import math
import sys
import time

import bpy
from mathutils import Matrix, Vector

CIRCLE_SEGMENTS = 1024  # as shutter's own meshes


def emission_material(name, rgb):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    nodes = material.node_tree.nodes
    nodes.clear()
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (*rgb, 1.0)
    emission.inputs["Strength"].default_value = 1.0
    output = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(emission.outputs[0], output.inputs["Surface"])
    return material


def mesh_object(name, vertices, faces, rgb):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(vertices, [], faces)
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.data.materials.append(emission_material(name, rgb))
    return obj


def seconds():
    # Drivers see the frame with its subframe, so motion blur follows the curve itself.
    return "(frame / %r)" % SCENE["fps"]


def drive(obj, path, index, expression):
    curve = obj.driver_add(path, index)
    curve.driver.type = "SCRIPTED"
    curve.driver.expression = expression


def move_linearly(obj, start, velocity):
    for axis in range(3):
        drive(obj, "location", axis, "%r + %r * %s" % (start[axis], velocity[axis], seconds()))


def disk(cx, cy, radius):
    step = 2 * math.pi / CIRCLE_SEGMENTS
    vertices = [(cx, cy, 0.0)] + [(cx + radius * math.cos(i * step), cy + radius * math.sin(i * step), 0.0)
                                  for i in range(CIRCLE_SEGMENTS)]
    faces = [(0, 1 + i, 1 + (i + 1) % CIRCLE_SEGMENTS) for i in range(CIRCLE_SEGMENTS)]
    return vertices, faces


def annulus(cx, cy, inner, outer):
    step = 2 * math.pi / CIRCLE_SEGMENTS
    vertices, faces = [], []
    for i in range(CIRCLE_SEGMENTS):
        c, s = math.cos(i * step), math.sin(i * step)
        vertices += [(cx + inner * c, cy + inner * s, 0.0), (cx + outer * c, cy + outer * s, 0.0)]
        a, b = 2 * i, 2 * ((i + 1) % CIRCLE_SEGMENTS)
        faces += [(a, a + 1, b + 1), (a, b + 1, b)]
    return vertices, faces


def wheel(w):
    if w["hub_radius"] > 0:
        mesh_object(w["label"] + "/hub", *disk(w["center"][0], w["center"][1], w["hub_radius"]), w["hub_color"])
    if w["rim_width"] > 0:
        mesh_object(w["label"] + "/rim", *annulus(w["center"][0], w["center"][1], w["radius"] - w["rim_width"],
                                                   w["radius"]), w["rim_color"])
    vertices, faces = [], []
    half, x0, x1 = 0.5 * w["spoke_width"], w["hub_radius"], w["spoke_outer_x"]
    for i in range(w["spokes"]):
        a = 2 * math.pi * i / w["spokes"]
        c, s = math.cos(a), math.sin(a)
        corners = [(x0, -half), (x1, -half), (x1, half), (x0, half)]
        base = len(vertices)
        vertices += [(c * x - s * y, s * x + c * y, 0.0) for x, y in corners]
        faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    spokes = mesh_object(w["label"] + "/spokes", vertices, faces, w["spoke_color"])
    spokes.location = (w["center"][0], w["center"][1], 0.0)
    # The angle at t seconds: the phase plus the integral of the speed ramp.
    t = seconds()
    drive(spokes, "rotation_euler", 2, "%r + %r * (%r * %s + 0.5 * %r * %s * %s)" % (
        w["phase"], 2 * math.pi, w["speed_start"], t, w["acceleration"], t, t))
    spokes.cycles.motion_steps = 4  # 8 steps an exposure: within a thousandth of a ramp's angle


def fence(f):
    o, d, up = Vector(f["origin"]), Vector(f["direction"]), Vector((0.0, 1.0, 0.0))
    vertices, faces = [], []
    for i in range(f["pickets"]):
        x0 = i * f["spacing"]
        base = len(vertices)
        for x, y in ((x0, 0.0), (x0 + f["picket_width"], 0.0), (x0 + f["picket_width"], f["height"]),
                     (x0, f["height"])):
            vertices.append(tuple(o + d * x + up * y))
        faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    pickets = mesh_object(f["label"] + "/pickets", vertices, faces, f["color"])
    move_linearly(pickets, (0.0, 0.0, 0.0), tuple(d * f["velocity"]))


def camera(c):
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.clip_start, data.clip_end = 1e-3, 1e6
    obj = bpy.data.objects.new("camera", data)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.scene.camera = obj
    if c["type"] == "orthographic":
        data.type = "ORTHO"
        data.ortho_scale = c["height"]
        start = (c["center"][0], c["center"][1], c["top_z"] + 10.0)
    else:
        data.type = "PERSP"
        data.angle_y = math.radians(c["fov"])
        position, forward = Vector(c["position"]), (Vector(c["look_at"]) - Vector(c["position"])).normalized()
        right = forward.cross(Vector(c["up"])).normalized()
        up = right.cross(forward)
        # A Blender camera looks down its -Z with +Y up.
        obj.rotation_euler = Matrix((right, up, -forward)).transposed().to_euler()
        start = tuple(position)
    move_linearly(obj, start, c["velocity"])


def world(rgb):
    sky = bpy.data.worlds.new("sky")
    sky.use_nodes = True
    background = sky.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (*rgb, 1.0)
    background.inputs["Strength"].default_value = 1.0
    bpy.context.scene.world = sky


def settings(s):
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.render.resolution_x, scene.render.resolution_y = s["width"], s["height"]
    scene.render.resolution_percentage = 100
    scene.render.fps = round(s["fps"])
    scene.render.fps_base = round(s["fps"]) / s["fps"]
    scene.frame_start, scene.frame_end = 0, s["frames"] - 1
    scene.render.use_motion_blur = s["shutter"] > 0
    scene.render.motion_blur_shutter = s["shutter"]
    scene.cycles.motion_blur_position = "START"
    scene.cycles.pixel_filter_type = "BOX"
    scene.cycles.filter_width = 1.0
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 0
    scene.cycles.caustics_reflective = scene.cycles.caustics_refractive = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure, scene.view_settings.gamma = 0.0, 1.0
    image = scene.render.image_settings
    image.file_format, image.color_mode, image.color_depth, image.exr_codec = "OPEN_EXR", "RGB", "32", "ZIP"


def build():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    settings(SCENE)
    world(SCENE["background"])
    camera(SCENE["camera"])
    for obj in SCENE["objects"]:
        {"wheel": wheel, "fence": fence}[obj["kind"]](obj)


def render(argv):
    # -- --output frame_%04d.exr [--frames A-B] [--resolution WxH] [--spp N]
    #    [--sampler sobol|pmj] [--adaptive-threshold T] [--seed S] [--threads N]
    options = dict(zip(argv[::2], argv[1::2]))
    scene = bpy.context.scene
    if "--resolution" in options:  # the camera's vertical extent stays, as in shutter
        width, _, height = options["--resolution"].partition("x")
        scene.render.resolution_x, scene.render.resolution_y = int(width), int(height)
    scene.cycles.samples = int(options.get("--spp", 16))
    scene.cycles.sampling_pattern = {"sobol": "SOBOL", "pmj": "PROGRESSIVE_MULTI_JITTER"}[
        options.get("--sampler", "sobol")]
    threshold = float(options.get("--adaptive-threshold", 0))
    scene.cycles.use_adaptive_sampling = threshold > 0
    if threshold > 0:
        scene.cycles.adaptive_threshold = threshold
    scene.cycles.seed = int(options.get("--seed", 0))
    if "--threads" in options:
        scene.render.threads_mode, scene.render.threads = "FIXED", int(options["--threads"])
    first, _, last = options.get("--frames", "%d-%d" % (scene.frame_start, scene.frame_end)).partition("-")
    for frame in range(int(first), int(last or first) + 1):
        scene.frame_set(frame)
        scene.render.filepath = options["--output"] % frame
        # Timed as a caller of Cycles sees it: sync, BVH, render and the file written.
        start = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        print("render call: frame %d, %.6f s" % (frame, time.perf_counter() - start))


build()
if "--" in sys.argv and "--output" in sys.argv[sys.argv.index("--"):]:
    render(sys.argv[sys.argv.index("--") + 1:])
)py";
}

}  // namespace shutter
