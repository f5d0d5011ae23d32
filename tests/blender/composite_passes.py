# Blender's compositor reading a shutter multi-layer EXR, as a compositing user would: the
# Cryptomatte node picks a matte by name, and the Vector Blur node blurs the beauty along the
# vector pass. Run headless:
#   blender -b --factory-startup --python composite_passes.py -- IN.exr W H MATTE_NAME OUT_DIR
# for an IN.exr of W x H pixels (Blender knows a multi-layer file's size only once its
# compositor has read it) writes OUT_DIR/matte.exr (the matte, in R, G, B) where the file has
# a Cryptomatte layer, and OUT_DIR/vector_blur.exr (its beauty blurred over a frame interval)
# where it has the vectors and depth passes.
import sys

import bpy

source, width, height, matte_name, out_dir = sys.argv[sys.argv.index("--") + 1:][:5]

scene = bpy.context.scene
image = bpy.data.images.load(source)
scene.render.resolution_x, scene.render.resolution_y = int(width), int(height)
scene.render.resolution_percentage = 100
scene.render.use_compositing = True
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
scene.view_settings.view_transform = "Standard"
scene.display_settings.display_device = "None"
scene.use_nodes = True
tree = scene.node_tree
for node in list(tree.nodes):
    tree.nodes.remove(node)

picture = tree.nodes.new("CompositorNodeImage")
picture.image = image

outputs = {}
matte = tree.nodes.new("CompositorNodeCryptomatteV2")
matte.source = "IMAGE"
matte.image = image
if matte.bl_rna.properties["layer_name"].enum_items:  # the file has a Cryptomatte layer
    matte.matte_id = matte_name
    tree.links.new(picture.outputs["Combined"], matte.inputs["Image"])
    outputs["matte"] = matte.outputs["Matte"]

# Vector Blur orders surfaces by depth: with one depth for all it blurs nothing.
if "Vector" in picture.outputs and "depth" in picture.outputs:
    blur = tree.nodes.new("CompositorNodeVecBlur")
    blur.samples = 64
    blur.factor = 1.0
    blur.use_curved = False
    tree.links.new(picture.outputs["Combined"], blur.inputs["Image"])
    tree.links.new(picture.outputs["depth"], blur.inputs["Z"])
    tree.links.new(picture.outputs["Vector"], blur.inputs["Speed"])
    outputs["vector_blur"] = blur.outputs["Image"]

composite = tree.nodes.new("CompositorNodeComposite")
for name, socket in outputs.items():
    tree.links.new(socket, composite.inputs["Image"])
    scene.render.filepath = f"{out_dir}/{name}.exr"
    bpy.ops.render.render(write_still=True)
