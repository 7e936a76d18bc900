# Run by Blender (blender -b --factory-startup --python blender_list_layers.py -- FILE.exr):
# loads FILE.exr into a compositor Image node, as a user who drags it into the compositor
# does, and prints the image type and the node's outputs, one line each:
#   image type: MULTILAYER
#   outputs: Combined Alpha Depth N P albedo ...
# Blender makes one output per layer it recognises (LAYER.CHANNEL, plus R G B A as Combined
# and Alpha and Z as Depth); a channel it does not place in a layer gets none.
import sys

import bpy

path = sys.argv[sys.argv.index("--") + 1]
image = bpy.data.images.load(path)
scene = bpy.context.scene
scene.use_nodes = True
node = scene.node_tree.nodes.new("CompositorNodeImage")
node.image = image
print("image type:", image.type)
print("outputs:", " ".join(o.name for o in node.outputs if o.enabled))
