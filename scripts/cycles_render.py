# Renders a glTF file with Blender's Cycles (CPU) to a linear EXR, for
# scripts/bench-vs-cycles.sh. Runs inside Blender:
#   blender -b --factory-startup --python scripts/cycles_render.py -- \
#       SCENE.gltf OUT.exr WIDTH HEIGHT SPP THREADS BOUNCES SEED
# Prints one line "cycles-render: {json}" with the render's wall time in seconds (the
# render call alone: not Blender's start-up or the glTF import).
import json
import sys
import time

import numpy

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402


def specular_factors(gltf_path):
    """glTF material name -> KHR_materials_specular specularFactor, where the file has one."""
    if not gltf_path.endswith(".gltf"):
        return {}
    with open(gltf_path, encoding="utf-8") as f:
        doc = json.load(f)
    factors = {}
    for material in doc.get("materials", []):
        specular = material.get("extensions", {}).get("KHR_materials_specular")
        if specular is not None and "name" in material:
            factors[material["name"]] = float(specular.get("specularFactor", 1.0))
    return factors


def main():
    args = sys.argv[sys.argv.index("--") + 1 :]
    gltf, output = args[0], args[1]
    width, height, spp, threads, bounces, seed = (int(a) for a in args[2:8])

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=gltf)
    scene = bpy.context.scene

    # The importer may leave KHR_materials_specular out: Blender's Specular 0.5 is F0 = 0.04
    # (IOR 1.5), which the factor scales.
    factors = specular_factors(gltf)
    for material in bpy.data.materials:
        if material.name in factors and material.node_tree is not None:
            for node in material.node_tree.nodes:
                if node.type == "BSDF_PRINCIPLED":
                    node.inputs["Specular"].default_value = 0.5 * factors[material.name]

    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if not cameras:
        sys.exit("cycles-render: the scene has no camera")
    scene.camera = cameras[0]
    world = bpy.data.worlds.new("black")  # no environment: the file's emitters alone
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world

    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = spp
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.seed = seed
    cycles.max_bounces = bounces
    cycles.diffuse_bounces = bounces
    cycles.glossy_bounces = bounces
    cycles.transmission_bounces = bounces
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    scene.render.resolution_x = width
    scene.render.resolution_y = height
    scene.render.resolution_percentage = 100
    scene.render.use_file_extension = False
    scene.render.filepath = output
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_mode = "RGB"
    settings.color_depth = "32"
    scene.view_settings.view_transform = "Standard"

    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    seconds = time.perf_counter() - start
    print("cycles-render: " + json.dumps({"render_s": seconds, "spp": spp, "output": output}), flush=True)


main()
