# The two guidance datasets of docs/dataset.md, written once for the scripts that source this
# file (after `cargo build --release -p cnrrt-cli`), and the trials' larger and turned ones.
# Each writes its folder unless the folder's index.json already records exactly these city
# files, this number of maps and the same turning of the city crops, and it has walks.npy and
# octile_walks.npy (a folder from before index.json named its cities, or before those files,
# is written again).
#   source scripts/datasets.sh; dataset_three_scales target/dataset [MAPS]
#   dataset_three_scales_rotated DIR [MAPS]   the same maps with every city crop turned by a
#                                             random angle (`cnrrt dataset --rotate-city-crops`)
#   write_dataset DIR CITY_FILES [MAPS] [ROTATE] [FAMILIES]   any other city files or families
#                                             (scripts/city_ceiling.sh, scripts/city_only.sh)
cities_three_scales=fixtures/movingai/Berlin_0_256.map,fixtures/movingai/Berlin_0_512.map,fixtures/movingai/Berlin_0_1024.map

write_dataset() { # folder, city files (comma-separated), maps (2500 unless given), rotate (0 or 1),
                  # families (comma-separated; the five unless given)
    local want names maps=${3:-2500} rotate=${4:-0} families=${5:-thin-walls,maze,curved,rooms,city-crop} flags=()
    [[ $rotate == [01] ]] || { echo "write_dataset: rotate '$rotate'; expected 0 or 1" >&2; return 2; }
    [[ $rotate == 1 ]] && flags=(--rotate-city-crops)
    want="$(tr ',' '\n' <<<"$2" | xargs -n1 basename | paste -sd, -) $maps $rotate $families"
    names=$(python3 -c 'import json,sys; i=json.load(open(sys.argv[1])); print(",".join(i.get("cities") or []), i["maps"], int(i.get("rotate_city_crops", False)), ",".join(i.get("families") or []))' \
        "$1/index.json" 2>/dev/null || true)
    # A folder written before walks.npy or octile_walks.npy existed is written again (the
    # walk-channel models read them).
    [ -f "$1/walks.npy" ] && [ -f "$1/octile_walks.npy" ] || names=
    [ "$names" = "$want" ] || target/release/cnrrt dataset --out "$1" --maps "$maps" --pairs 10 \
        --families "$families" --cities "$2" ${flags[@]+"${flags[@]}"}
}
# The shipped model's dataset: Berlin crops at 256, 512 and 1024 cells a side (2500 maps;
# more when MAPS is given: map i has seed 10000 + i, so the first 2500 are the same).
dataset_three_scales() { write_dataset "$1" "$cities_three_scales" "${2:-2500}"; }
# The same maps, the city crops turned (docs/decisions.md, "City crops at random angles").
dataset_three_scales_rotated() { write_dataset "$1" "$cities_three_scales" "${2:-2500}" 1; }
# The earlier dataset (the shipped network's epochs 1–12, the candidate architectures).
dataset_berlin_1024() { write_dataset "$1" fixtures/movingai/Berlin_0_1024.map; }
