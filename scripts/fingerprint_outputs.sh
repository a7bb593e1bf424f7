#!/usr/bin/env bash
# Runs the shipped scenarios (the reference study, the agreement suite, the engine cases) through every
# engine that can run them, and a batch over the three bundled records, and prints one SHA-256 line per
# output file. Two builds that print the same lines wrote the same bytes: this is how a refactoring
# proves it changed no result.
#
#   scripts/fingerprint_outputs.sh BUILD_DIR OUT_DIR > fingerprint.txt
#   diff before.txt after.txt        # empty: every output byte-identical
#
# Only what cannot repeat is masked: the wall times (wall_time_s in JSON and CSV, the compare
# report's wall-time column) and the folders records were read from (in JSON, CSV and the batch's
# record column) and outputs written to.
# Everything else, numbers, names and key order included, is compared as written. Run from the repository's root; BUILD_DIR holds the slidelab binary.
set -euo pipefail
build=$(cd "$1" && pwd)
out=$2
slidelab="$build/slidelab"
rm -rf "$out"
mkdir -p "$out/run" "$out/compare" "$out/batch"
out=$(cd "$out" && pwd)

# FINGERPRINT_ENGINES="newmark decoupled coupled" limits the runs to those engines (a change to the
# native solver need not wait for the physics engines).
engines=${FINGERPRINT_ENGINES:-$("$slidelab" engines | awk -F'\t' '$2 !~ /not compiled/ {print $1}')}
for scenario in scenarios/*.yaml scenarios/agreement/*.yaml scenarios/engines/*.yaml; do
  for engine in $engines; do
    # An engine that cannot run a scenario exits 3 and writes nothing: that is part of the fingerprint.
    code=0
    "$slidelab" run "$scenario" --engines "$engine" --out "$out/run" >/dev/null 2>&1 || code=$?
    echo "exit $code: run $scenario --engines $engine" >> "$out/run/exit_codes.txt"
  done
done
"$slidelab" compare scenarios/botero_romo_free.yaml scenarios/botero_romo_fixed.yaml --out "$out/compare" \
  --no-plots >/dev/null 2>&1 || echo "compare exit $?" >> "$out/compare/exit_codes.txt"

# Absolute: a manifest's paths are relative to its own folder.
records=$(cd "${FINGERPRINT_RECORDS:-data/records}" && pwd)
cat > "$out/batch/manifest.csv" <<CSV
id,record,format,dt,ky_g,polarity,engine
pet-n,$records/CapeMendocino1992_PET-000,column,0.02,0.10,both,newmark
pet-d,$records/CapeMendocino1992_PET-000,column,0.02,0.10,both,decoupled
pet-c,$records/CapeMendocino1992_PET-000,column,0.02,0.10,both,coupled
lgp-n,$records/LomaPrieta1989_LGP-000,column,0.005,0.15,both,newmark
lgp-c,$records/LomaPrieta1989_LGP-000,column,0.005,0.15,both,coupled
rrs-n,$records/Northridge1994_RRS-228,column,0.01,0.20,both,newmark
rrs-d,$records/Northridge1994_RRS-228,column,0.01,0.20,both,decoupled
CSV
"$slidelab" batch "$out/batch/manifest.csv" --out "$out/batch/results" --threads 1 --series --no-progress \
  >/dev/null 2>&1 || echo "batch exit $?" >> "$out/batch/exit_codes.txt"

# Mask the wall times, the folder a record was read from (the scenario JSON echoes its path) and the
# output folder (compare's report names the files it wrote), then hash every file in a stable order.
records_folder='[^",]*/(CapeMendocino1992_PET-000|LomaPrieta1989_LGP-000|Northridge1994_RRS-228)'
mask() {
  case "$1" in
    *.json) sed -E -e 's/("wall_time_s": *)[-0-9.eE+]+/\10/g' -e "s#$records_folder#\1#g" -e "s#$out/#OUT/#g" "$1" ;;
    *results.csv) sed -E "s#$records_folder#\1#g" "$1" |
                    awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "wall_time_s") c = i}
                             {if (c) $c = "0"; print}' OFS=, | sort ;;
    *.md) sed -E 's/\| [0-9.]+ \|$/| 0 |/' "$1" ;;
    *) sed -E "s#$records_folder#\1#g" "$1" ;;
  esac
}
(cd "$out" && find . -type f ! -name manifest.csv | LC_ALL=C sort) | while read -r file; do
  echo "$(mask "$out/$file" | sha256sum | cut -c1-64)  $file"
done
