#!/usr/bin/env bash
# Regenerates the seed corpora of the fuzz targets, tests/fuzz/corpus/<target>/, from the
# project's own inputs. Run from anywhere; the result is committed (ci-fuzz.sh only reads it).
#   scenario: config/scenarios/*.yaml, tests/data/good/scenario_*.yaml, tests/data/bad/ (scenario files);
#             `scene:` lines are rewritten to `scene: scene.yaml`, the valid scene the harness
#             keeps in its work directory, so that the seeds reach the rest of the loader
#   scene:    scenes/*.yaml, tests/data/good/scene_*.yaml, tests/data/bad/scene_*.yaml
#   set:      tests/data/bad_set.txt (the --set arguments), one seed per key of `episervo keys`
#             (KEY=DEFAULT, read from the README's key table) and a few seeds with several
#             overrides (separated by NUL bytes, see fuzz_harness.h)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
corpus="$root/tests/fuzz/corpus"
rm -rf "$corpus"
mkdir -p "$corpus/scenario" "$corpus/scene" "$corpus/set"

scenario_seed() {  # $1 source file, $2 seed name
  sed -E 's/^scene:.*/scene: scene.yaml/' "$1" > "$corpus/scenario/$2"
}
for f in "$root"/config/scenarios/*.yaml; do scenario_seed "$f" "config-$(basename "$f")"; done
for f in "$root"/tests/data/good/scenario_*.yaml; do scenario_seed "$f" "good-$(basename "$f")"; done
for f in "$root"/tests/data/bad/*.yaml; do
  case "$(basename "$f")" in scene_*) continue ;; esac
  scenario_seed "$f" "bad-$(basename "$f")"
done

for f in "$root"/scenes/*.yaml; do cp "$f" "$corpus/scene/scenes-$(basename "$f")"; done
for f in "$root"/tests/data/good/scene_*.yaml; do cp "$f" "$corpus/scene/good-$(basename "$f")"; done
for f in "$root"/tests/data/bad/scene_*.yaml; do cp "$f" "$corpus/scene/bad-$(basename "$f")"; done
# the test scenes reference textures/poster.png, as the harness's work directory has
sed -i -E 's#\.\./good/textures/#textures/#' "$corpus"/scene/*.yaml

n=0
while IFS=$'\t' read -r set key expected; do
  case "$set" in '#'* | '') continue ;; esac
  n=$((n + 1))
  printf '%s' "$set" > "$corpus/set/bad-$(printf '%02d' "$n")"
done < "$root/tests/data/bad_set.txt"
# KEY=DEFAULT for every key of the README's table (| `key` | `default` | ...)
grep -E '^\| `[a-z_.A-Z]+` \| `' "$root/README.md" | sed -E 's/^\| `([^`]+)` \| `([^`]*)`.*/\1=\2/' |
  while read -r line; do printf '%s' "$line" > "$corpus/set/key-${line%%=*}"; done
printf 'robot.initial_pose=[7,-18,9]\0camera.noise_px=1\0epipoles.source=estimated' > "$corpus/set/multi-1"
printf 'controller={kc: 0.5, kt: 0.7}\0sim={dt_s: 0.02, duration_s: 30}' > "$corpus/set/multi-2"
printf 'scene=\0name=a b c\0sim.seed=18446744073709551615' > "$corpus/set/multi-3"
printf 'robot.initial_pose=[ -3 , -8 , -30 ]\0camera.image_size_px=[800, 600]' > "$corpus/set/multi-4"
printf 'controller=\n  kc: 0.5\n  kt: 0.7' > "$corpus/set/multi-5"  # a block map as the value

for t in scenario scene set; do echo "$t: $(ls "$corpus/$t" | wc -l) seeds"; done
