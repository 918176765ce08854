# Adit::viz, the SDK's support library: what visualizers and importers share
# (grid sampling, derived scalars and principal stresses, contour bands and
# meshes, value lists, stored scalars, axis frames and file axis mappings).
# The host links it too, so a third-party plugin uses exactly the code the
# bundled ones do. Static and position independent: each plugin carries its
# own hidden copy (sdk/CMakeLists.txt, adit_support_library); headers
# install as <adit/viz/...>.
adit_support_library(viz)
