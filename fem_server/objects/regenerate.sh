#!/bin/sh
# Rebuild the reference meshes (*.msh, format 4.1 ASCII) from their .geo with
# the gmsh CLI (Debian 12: gmsh 4.8.4). The element size, the 2D/3D algorithms
# and the random seed are fixed in each .geo; one thread makes the result
# reproducible byte for byte on the same gmsh version.
#   usage: fem_server/objects/regenerate.sh [name ...]   (default: all)
set -eu
cd "$(dirname "$0")"
GMSH=${GMSH:-gmsh}
# The *_fine meshes are the simulated world's "true" objects: the same .geo
# with a smaller element size (>= 1.5x the model's nodes).
names=${*:-"foam_block foam_arch foam_column foam_block_fine foam_arch_fine foam_column_fine"}
for name in $names; do
  case "$name" in
    foam_block_fine) geo=foam_block; size="-setnumber h 0.0085" ;;
    foam_arch_fine) geo=foam_arch; size="-setnumber h 0.009" ;;
    foam_column_fine) geo=foam_column; size="-setnumber h 0.011" ;;
    *) geo=$name; size="" ;;
  esac
  "$GMSH" "$geo.geo" -3 -format msh41 -nt 1 -v 2 $size -o "$name.msh"
  echo "$name.msh: $(sed -n '/^\$Nodes/{n;p;}' "$name.msh" | cut -d' ' -f2) nodes"
done
