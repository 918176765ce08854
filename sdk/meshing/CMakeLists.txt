# Adit::meshing, the SDK's support library for meshers: cleaning polylines,
# arc-length resampling that keeps corners, plane normals and the tiling of
# stacked rings into triangles, shared by the extrusion, skin and facer
# meshers. Static, position independent and hidden like Adit::viz
# (adit_support_library in sdk/CMakeLists.txt); headers install as
# <adit/meshing/...>.
adit_support_library(meshing)
