#!/usr/bin/env bash
# The reports under docs/results/ from the study's sweep directories (docs/results/README.md
# lists the sweeps and the commands that made them). Usage: make_reports.sh RUNS_DIR [GRANBOX]
set -euo pipefail
R=${1:?usage: make_reports.sh RUNS_DIR [GRANBOX]}
G=${2:-$(cd "$(dirname "$0")/../.." && pwd)/build/release/src/app/granbox}
OUT=$(cd "$(dirname "$0")" && pwd)
have() { for d in "$@"; do [ -f "$R/$d/sweep.json" ] || [ -f "$R/$d/scene.toml" ] || return 1; done; }
some() { for d in "$@"; do [ -e "$R/$d" ] && echo "$R/$d"; done; }

# Constant velocity: the type IV duo over the 11 separations, box2d 30 s, seeds 1, 2 and 3
# (three packings per separation: the spread over seeds and the variation along the series);
# the single-intruder levels on the same three seeds (box2d 30 s). The dem single-intruder
# level is in the engines report below.
"$G" report $(some duo_dy_box2d_30s duo_dy_box2d_30s_seed2 duo_dy_box2d_30s_seed3) \
  $(for d in single_box2d_30s single_box2d_30s_seed2 single_box2d_30s_seed3; do [ -e "$R/$d" ] && echo --reference "$R/$d"; done) \
  --frames "duo_velocity_dy@box2d/gap_1.5" --windows 5,20,30 -o "$OUT/velocity_duo_box2d_30s"

# The same series at the paper's length (100 s or the far wall), box2d: gap_0 and gap_1 ran
# fresh, the other cases and the single intruder were extended from the 30 s runs
# (docs/results/README.md); the dem single-intruder level over 5-20 s.
if have duo_dy_box2d_100s; then
  "$G" report "$R/duo_dy_box2d_100s" \
    $(for d in single_box2d_100s single_dem_20s; do [ -e "$R/$d" ] && echo --reference "$R/$d"; done) \
    --frames gap_1 --windows 5,20,30,60,100 -o "$OUT/velocity_duo_box2d_100s"
fi

# The duo on both engines over the first 20 s: box2d's 30 s runs beside dem's 20 s runs of the
# same packings (only some separations ran on dem); engines.csv compares them over 5-20 s.
# (velocity_duo_engines_20s_gap_0.5/ is the same report, made in a later session on run
# directories that held gap 0.5 only on dem, and velocity_duo_engines_20s_gaps_0.25-4/ with
# --cases gap_0.25,gap_0.5,gap_1.5,gap_2.5,gap_3,gap_3.5,gap_4, two sessions later: with every
# run directory this block makes one report.)
if have duo_dy_box2d_30s duo_dy_dem_20s; then
  "$G" report "$R/duo_dy_box2d_30s" "$R/duo_dy_dem_20s" \
    $(for d in single_box2d_30s single_dem_20s; do [ -e "$R/$d" ] && echo --reference "$R/$d"; done) \
    --frames "duo_velocity_dy@dem/gap_1" --windows 5,10,15,20 -o "$OUT/velocity_duo_engines_20s"
fi

# Constant thrust: every type on dem (type IV and III on three seeds), types IV and III on
# box2d too (three seeds each), type I and II on box2d where they ran.
"$G" report $(some thrust_IV_dem thrust_IV_dem_seed2 thrust_IV_dem_seed3 thrust_III_dem \
  thrust_I_dem thrust_II_dem thrust_IV_box2d thrust_IV_box2d_seed2 thrust_IV_box2d_seed3 \
  thrust_III_box2d) --frames "thrust_type_I/dx_d=3.75_dy_d=1.25" -o "$OUT/thrust"

# The packing-fraction series (type I (3.75, 1.88) under thrust), on dem.
if have packing_fraction_dem; then
  "$G" report "$R/packing_fraction_dem" -o "$OUT/packing_fraction_dem"
fi

# The packing-fraction series on both engines (the same packings).
if have packing_fraction_dem packing_fraction_box2d; then
  "$G" report "$R/packing_fraction_box2d" "$R/packing_fraction_dem" -o "$OUT/packing_fraction_engines"
fi

# Type II under thrust on both engines (the same packings; the dem runs are those of thrust/).
if have thrust_II_dem thrust_II_box2d; then
  "$G" report "$R/thrust_II_box2d" "$R/thrust_II_dem" -o "$OUT/thrust_type_II_engines"
fi

# Type I under thrust on both engines (the same packings; the dem runs are those of thrust/).
if have thrust_I_dem thrust_I_box2d; then
  "$G" report "$R/thrust_I_box2d" "$R/thrust_I_dem" \
    --frames "thrust_type_I@box2d/dx_d=3.75_dy_d=1.25" -o "$OUT/thrust_type_I_engines"
fi

# The sensitivity runs on box2d for the first 30 s (V = 7.5 mm/s, 5/6 mm grains, Lx doubled),
# beside the reference case (gap 1.5 of the 30 s series, seed 1) in the drag windows.
if have sensitivity_box2d_30s; then
  "$G" report "$R/sensitivity_box2d_30s" \
    $([ -e "$R/duo_dy_box2d_30s/gap_1.5" ] && echo --reference "$R/duo_dy_box2d_30s/gap_1.5") \
    --windows 5,10,20,30 -o "$OUT/sensitivity_box2d_30s"
fi

# The periodic-x sensitivity case, dem's, for the first 20 s, beside its walled reference (gap 1.5
# of the dem 20 s duo, seed 1) in the drag windows.
if have sensitivity_dem_20s; then
  "$G" report "$R/sensitivity_dem_20s" --cases periodic_x_dem \
    $([ -e "$R/duo_dy_dem_20s/gap_1.5" ] && echo --reference "$R/duo_dy_dem_20s/gap_1.5") \
    --windows 5,10,15,20 -o "$OUT/sensitivity_dem_20s"
fi

# The two thrust patterns in doubt on three seeds, both engines: type I (3.75, 1.25), the one
# dem clump of seed 1, and type I (3.75, 1.88) at phi = 0.72, where dem's seed-1 trailers
# caught the leader. Seeds 2 and 3 ran with --set run.seed=N --cases NAME (docs/results/README.md).
if have thrust_I_box2d_seed2 thrust_I_box2d_seed3 thrust_I_dem_seed2 thrust_I_dem_seed3 \
  phi_box2d_seed2 phi_box2d_seed3 phi_dem_seed2 phi_dem_seed3; then
  "$G" report $(some thrust_I_box2d thrust_I_box2d_seed2 thrust_I_box2d_seed3 thrust_I_dem \
    thrust_I_dem_seed2 thrust_I_dem_seed3 packing_fraction_box2d phi_box2d_seed2 phi_box2d_seed3 \
    packing_fraction_dem phi_dem_seed2 phi_dem_seed3) --cases "dx_d=3.75_dy_d=1.25,phi_0.72" \
    --frames "thrust_type_I@dem#2/dx_d=3.75_dy_d=1.25" -o "$OUT/thrust_patterns_3_seeds"
fi

# The single intruder on seeds 2 and 3 on both engines (box2d 30 s, dem 20 s, the same packing
# per seed); seed 1 is the reference of the engines report above.
if have single_box2d_30s_seed2 single_box2d_30s_seed3 single_dem_20s_seed2 single_dem_20s_seed3; then
  "$G" report "$R/single_box2d_30s_seed2" "$R/single_box2d_30s_seed3" "$R/single_dem_20s_seed2" \
    "$R/single_dem_20s_seed3" --windows 5,10,15,20 -o "$OUT/single_engines_20s_seeds_2-3"
fi

# The velocity duo on dem on the seed-2 packings, 20 s, beside dem's single intruder on seed 2:
# the separations that ran (docs/results/README.md); box2d's seed 2 is in velocity_duo_box2d_30s.
if have duo_dy_dem_20s_seed2 single_dem_20s_seed2; then
  "$G" report "$R/duo_dy_dem_20s_seed2" --reference "$R/single_dem_20s_seed2" \
    --cases gap_0,gap_0.5,gap_1,gap_1.5,gap_2,gap_5 --windows 5,10,15,20 -o "$OUT/velocity_duo_dem_20s_seed2"
fi

# The same on the seed-3 packings: the separations that ran, beside dem's single intruder on seed 3.
if have duo_dy_dem_20s_seed3 single_dem_20s_seed3; then
  "$G" report "$R/duo_dy_dem_20s_seed3" --reference "$R/single_dem_20s_seed3" \
    --cases gap_2,gap_5 --windows 5,10,15,20 -o "$OUT/velocity_duo_dem_20s_seed3"
fi

# Seed 3's gaps 0-1.5, which ran a session later into the same sweep directory (that session's
# report has no reference line: dem's single intruder on seed 3 was not on its machine).
if have duo_dy_dem_20s_seed3; then
  "$G" report "$R/duo_dy_dem_20s_seed3" \
    $([ -e "$R/single_dem_20s_seed3" ] && echo --reference "$R/single_dem_20s_seed3") \
    --cases gap_0,gap_0.25,gap_0.5,gap_1,gap_1.5 --windows 5,10,15,20 \
    -o "$OUT/velocity_duo_dem_20s_seed3_gaps_0-1.5"
fi

# The thrust regime map (scenes/paper/thrust_map.toml on dem, 20 s cap): seed 1 over all 48
# cases, with seeds 2 and 3 over the transition thrusts (0.14-0.4 N) where they ran, and box2d
# on four low-thrust cases of seed 1 (the thrust scenes' box2d settings, and dt = 1 ms with
# freezing: thrust_map_box2d_fast).
if have thrust_map; then
  "$G" report "$R/thrust_map" --frames "IV_dy3.0_thrust=0.3" -o "$OUT/thrust_map"
fi
trans=$(for g in single IV_dy1.88 IV_dy3.0 III; do for f in 0.14 0.16 0.18 0.2 0.25 0.3 0.4; do
  printf "%s," "${g}_thrust=$f"; done; done)
if have thrust_map thrust_map_seed2 thrust_map_seed3; then
  "$G" report "$R/thrust_map" $(some thrust_map_seed2 thrust_map_seed3) --cases "${trans%,}" \
    -o "$OUT/thrust_map_seeds_1-3"
fi
if have thrust_map thrust_map_box2d; then
  "$G" report "$R/thrust_map" $(some thrust_map_box2d thrust_map_box2d_fast) \
    --cases single_thrust=0.1,IV_dy1.88_thrust=0.1,IV_dy3.0_thrust=0.1,single_thrust=0.16 \
    -o "$OUT/thrust_map_engines"
fi

# The dem step (scenes/paper/dt_study.toml on three packings: -o dt_study, and --set
# run.seed=2, 3 into dt_study_seed2, dt_study_seed3): the report over the 36 cases, the drag per
# 5 s block (windows.csv), and dem's answers against the step (dt_table.md).
if have dt_study dt_study_seed2 dt_study_seed3; then
  "$G" report "$R/dt_study" "$R/dt_study_seed2" "$R/dt_study_seed3" --windows 1,5,10,15,20 \
    -o "$OUT/dt_study"
  /usr/bin/python3 "$OUT/dt_study/dt_table.py" "$R/dt_study" "$R/dt_study_seed2" \
    "$R/dt_study_seed3" > "$OUT/dt_study/dt_table.md"
fi

# The decisive constant-velocity series on dem over the whole run (scenes/paper/velocity_decisive.toml
# with --engine dem --set run.dem.dt=1e-5 --set run.threads=1, into velocity_decisive_dem):
# the report over the cases that completed, with time windows, then decisive.py's tables of the
# drag against the single intruder (decisive.md, runs.csv, drag_vs_gap.png,
# drag_vs_wall_distance.png) from the run directories.
if have velocity_decisive_dem; then
  "$G" report "$R/velocity_decisive_dem" --windows 5,20,40,60,80,100 \
    -o "$OUT/velocity_decisive_dem"
  rm -f "$OUT/velocity_decisive_dem/legacy_bins.csv"  # every run's own bins are at hand
  /usr/bin/python3 "$OUT/decisive.py" "$OUT/velocity_decisive_dem" "$R/velocity_decisive_dem"
fi

# The rest of the series, run in a later session (the first sweep's directories were gone):
# gaps 0, 0.5 and 5 on seeds 4-8 (`granbox sweep ... --cases gap_0_seed=4,...` into
# velocity_decisive_dem_seeds_4-8), and the long cell (velocity_decisive_long.toml, the same
# settings, every case on seeds 1-3, into velocity_decisive_long_dem). Their
# own reports, then decisive.py over them with the committed results of the first 33 runs as
# --prior (runs.csv, legacy_bins.csv: decisive.py's docstring).
if have velocity_decisive_dem_seeds_4-8; then
  "$G" report "$R/velocity_decisive_dem_seeds_4-8" --windows 5,20,40,60,80,100 \
    -o "$OUT/velocity_decisive_dem_seeds_4-8"
fi
if have velocity_decisive_long_dem; then
  "$G" report "$R/velocity_decisive_long_dem" --windows 5,20,40,60,80,100 \
    -o "$OUT/velocity_decisive_long_dem"
fi
if have velocity_decisive_dem_seeds_4-8 || have velocity_decisive_long_dem; then
  /usr/bin/python3 "$OUT/decisive.py" "$OUT/velocity_decisive_dem" --prior "$OUT/velocity_decisive_dem" \
    $(some velocity_decisive_dem_seeds_4-8 velocity_decisive_long_dem)
fi

# The velocity duo over 5-20 s on both engines, every separation and single-intruder seed that
# ran on dem, gathered from the reports above (their tables; no run directory needed). Run after
# them: the dem separations are spread over the reports of several sessions.
/usr/bin/python3 "$OUT/combine_velocity_duo.py" "$OUT/velocity_duo_engines_20s_all" \
  $(for d in velocity_duo_engines_20s velocity_duo_engines_20s_gap_0.5 velocity_duo_engines_20s_gaps_0.25-4 \
    velocity_duo_box2d_30s single_engines_20s_seeds_2-3 velocity_duo_dem_20s_seed2 \
    velocity_duo_dem_20s_seed3 velocity_duo_dem_20s_seed3_gaps_0-1.5; do [ -d "$OUT/$d" ] && echo "$OUT/$d"; done)

# box2d near the yield thrust: the 0.1 N gap-2 duo on box2d at several settings, before and after
# the push threshold (docs/results/README.md, "box2d near the yield thrust", has the commands),
# beside dem on three packings.
if have thrust_map_dem_0.1N_seed1 creep_box2d_push_dt1ms_100s; then
  creep_runs=()
  for p in "dem seed 1=thrust_map_dem_0.1N_seed1" "dem seed 2=thrust_map_dem_0.1N_seed2" \
    "dem seed 3=thrust_map_dem_0.1N_seed3" "box2d dt 1 ms, 100 s=creep_box2d_push_dt1ms_100s" \
    "box2d dt 0.2 ms (defaults)=creep_box2d_push_dt0.2ms" "box2d dt 1 ms, freezing=creep_box2d_push_dt1ms_freeze" \
    "before: box2d dt 1 ms=creep_box2d_dt1ms" "before: box2d dt 1 ms, freezing=creep_box2d_dt1ms_freeze" \
    "before: box2d dt 0.2 ms (defaults)=creep_box2d_dt0.2ms" "before: box2d dt 1 ms, 100 iterations=creep_box2d_dt1ms_vi100" \
    "before: box2d dt 1 ms, restitution_threshold 0.05 m/s=creep_box2d_dt1ms_rt0.05"; do
    [ -e "$R/${p#*=}" ] && creep_runs+=("${p%%=*}=$R/${p#*=}")
  done
  /usr/bin/python3 "$OUT/creep.py" "$OUT/thrust_creep_0.1N" "${creep_runs[@]}"
fi

# The thrust map's low-thrust cases on both engines, seed 1 (box2d at the scene's settings, with
# the push threshold; dem the same cases again): six cases of 0.1 and 0.16 N per intruder.
if have thrust_map_box2d thrust_map_dem_subset; then
  "$G" report "$R/thrust_map_box2d" "$R/thrust_map_dem_subset" \
    --cases single_thrust=0.1,IV_dy1.88_thrust=0.1,IV_dy3.0_thrust=0.1,single_thrust=0.16,III_thrust=0.1,IV_dy3.0_thrust=0.16 \
    -o "$OUT/thrust_map_engines_low"
fi
