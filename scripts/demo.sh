#!/usr/bin/env bash
# The README's demo command: installs what is missing, builds the release
# preset and runs the demo: pme_morph on its built-in pair (a tube that
# bends by 180 degrees while twisting by 270), or on the two meshes given;
# then (without arguments) the deformation example on a generated bar (a
# twist, a bend beside naive Poisson editing, a scale, turned normals, a
# moved vertex), the merging example (two hemispheres of different sizes;
# a tube attached onto a bumpy plane) and the denoising example on a
# generated noisy cube.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target pme_morph deform_bar merge_parts denoise_mesh
mkdir -p out/demo
cd out/demo
if [ $# -eq 0 ]; then
  ../../build/release/examples/pme_morph
  ../../build/release/examples/pme_morph --linear --out-dir linear_frames --frames 11
  echo "demo: Poisson frames in out/demo/pme_morph_frames, linear blending for comparison in out/demo/linear_frames"
  ../../build/release/examples/deform_bar
  echo "demo: the deformed bars in out/demo (twisted.off, bent.off, bent_naive.off, bent_scaled.off, normals_turned.off, vertex_moved.off)"
  ../../build/release/examples/merge_parts
  echo "demo: the merged meshes in out/demo (sphere.off, seam_on_a.off, seam_on_b.off, attached.off, attached_smoothed.off)"
  ../../build/release/examples/denoise_mesh 2>/dev/null
  echo "demo: the denoised cube in out/demo/denoised.off (and denoised_more.off, smoothed_region.off)"
else
  ../../build/release/examples/pme_morph "$@"
fi
