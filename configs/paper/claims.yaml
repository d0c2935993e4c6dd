# The paper's claims (Leung, Gorb, Manoonpong 2024; ../shared/design/
# paper-facts.md) and the rules that judge them: the one place where the
# paper's numbers and the rules are written. `scarab paper` judges a run's
# trial records by it (src/analysis/claims.cpp) and copies it beside its
# claims.json; the report reads both. Written 2026-12-17, before any run
# on seeds 1001-1020 under these rules; a change to it is a change of the
# rules, to be made before the run it judges.
#
# Every interval is 95 %: Wilson for one condition's rate, Newcombe's hybrid
# score for a difference of two rates, the percentile bootstrap by seed for
# means and differences of means (ARCHITECTURE.md "`scarab paper` and the
# claims").
#
# Part kinds and their rules (m = rate_margin):
#   rate           our k of N against the paper's k of n in one condition.
#                  Not reproduced when Fisher's exact test (two-sided) gives
#                  p < alpha, or our interval lies wholly outside
#                  [paper - m, paper + m]; reproduced when it lies wholly
#                  inside; otherwise inconclusive.
#   rise           the rise of the rate from one condition to another,
#                  against the paper's rise [lo, hi]: not reproduced when our
#                  interval lies wholly outside [lo - m, hi + m] or wholly
#                  below 0; reproduced when it lies inside that band and
#                  above 0; otherwise inconclusive.
#   largest_rise   "up to X points": the largest of several rises (the one
#                  with the larger estimate) judged as a rise against X; each
#                  rise has its own part beside it.
#   failure_mode   the share of the failures that are of one kind, against
#                  "most of them" (dominant_share): reproduced when the
#                  interval lies above it, not reproduced when below.
#   difference     mean(b) - mean(a) of a metric (direction larger: above 0
#                  reproduces, below 0 contradicts; smaller: the reverse),
#                  with at least min_trials_per_group trials on each side
#                  (fewer: inconclusive); with paper: [lo, hi] it is judged
#                  as a rise against that size, in the metric's unit, with
#                  the margin.
#   speed_range    for every condition of the experiment with at least
#                  min_successes successes, the mean ball speed of its
#                  successful trials against range; a condition with fewer is
#                  listed, not judged; with no condition to judge, the claim
#                  is not reproduced (the robot did not roll the ball).
# A claim is reproduced when every part is, not reproduced when any part is,
# inconclusive otherwise. An inconclusive part says how large its n (trials,
# failures or the smaller group) would have to be to decide it at the same
# estimate, or why no n would (the estimate on the band's edge; too few
# trials to estimate it). A condition a part names that has no trials in
# the run is an error.
rules:
  confidence: 0.95
  alpha: 0.05
  rate_margin: 0.2            # one trial in five: the paper's resolution
  dominant_share: 0.5
  bootstrap_resamples: 4000
  bootstrap_seed: 20240101    # fixed: claims replay bit for bit
  decide_up_to_trials: 2000   # the largest N the "what N decides" search tries
  min_trials_per_group: 5     # a difference needs this many trials on each side (the paper's five)

claims:
  - number: 1
    id: soft_flat_all_setups
    figure: Fig. 2D
    statement: On flat ground the soft ball is rolled 3 m in every setup (100 %).
    headline: 3
    parts:
      - {kind: rate, condition: soft/flat/NL/LCPG, paper: [5, 5]}
      - {kind: rate, condition: soft/flat/NL/LCPG+ROC, paper: [5, 5]}
      - {kind: rate, condition: soft/flat/FL/LCPG, paper: [5, 5]}
      - {kind: rate, condition: soft/flat/FL/LCPG+ROC, paper: [5, 5]}
      - {kind: rate, condition: soft/flat/FL+SM/LCPG+ROC, paper: [5, 5]}

  - number: 2
    id: rigid_flat_roc
    figure: Fig. 2D-F
    statement: >-
      Without ROC the rigid ball on flat ground fails, by falling off in pitch
      because the ball outruns the robot; ROC raises success by up to 80 points.
    headline: 6
    parts:
      - {kind: rate, condition: rigid/flat/NL/LCPG, paper: [0, 5]}
      - {kind: failure_mode, conditions: [rigid/flat/NL/LCPG], failure: fell_off_pitch}
      - {kind: rate, condition: rigid/flat/FL/LCPG, paper: [0, 5]}
      - {kind: failure_mode, conditions: [rigid/flat/FL/LCPG], failure: fell_off_pitch}
      # "up to 80": each setup's rise lies between the smallest five trials
      # show (one in five) and 80 points.
      - {kind: rise, from: rigid/flat/NL/LCPG, to: rigid/flat/NL/LCPG+ROC, paper: [0.2, 0.8]}
      - {kind: rise, from: rigid/flat/FL/LCPG, to: rigid/flat/FL/LCPG+ROC, paper: [0.2, 0.8]}
      # ... and the larger of them is the 80.
      - kind: largest_rise
        rises: [[rigid/flat/NL/LCPG, rigid/flat/NL/LCPG+ROC], [rigid/flat/FL/LCPG, rigid/flat/FL/LCPG+ROC]]
        paper: [0.8, 0.8]

  - number: 3
    id: tarsi_faster
    figure: Fig. 2C
    statement: Fin-ray tarsi on the front legs make rolling faster (more ground friction).
    parts:
      - kind: difference
        what: ball speed of the successful trials, FL - NL (the same balls, terrains and controllers)
        metric: ball_speed_cm_per_s
        successes_only: true
        a: {legs: NL}
        b: {legs: FL}
        direction: larger

  - number: 4
    id: soft_material_rigid_ball
    figure: Fig. 2C-D
    statement: >-
      Soft material on the hind legs makes rolling the rigid ball slower and
      raises its success on flat ground to 100 %.
    headline: 1
    parts:
      - kind: difference
        what: rigid-ball speed of the successful trials on flat ground, FL+SM - FL (LCPG+ROC)
        metric: ball_speed_cm_per_s
        successes_only: true
        a: {ball: rigid, terrain: flat, legs: FL, controller: lcpg+roc}
        b: {ball: rigid, terrain: flat, legs: FL+SM, controller: lcpg+roc}
        direction: smaller
      - {kind: rate, condition: rigid/flat/FL+SM/LCPG+ROC, paper: [5, 5]}

  - number: 5
    id: normal_legs_uneven
    figure: Fig. 2E-F
    statement: >-
      With normal legs on uneven ground LCPG succeeds 0 %; ROC raises it by up
      to 20 points (soft ball 20 %, rigid 0 %); the failures are sideways falls.
    headline: 1
    parts:
      - {kind: rate, condition: soft/uneven/NL/LCPG, paper: [0, 5]}
      - {kind: rate, condition: soft/uneven/NL/LCPG+ROC, paper: [1, 5]}
      - {kind: rate, condition: rigid/uneven/NL/LCPG, paper: [0, 5]}
      - {kind: rate, condition: rigid/uneven/NL/LCPG+ROC, paper: [0, 5]}
      - kind: failure_mode
        conditions: [soft/uneven/NL/LCPG, soft/uneven/NL/LCPG+ROC, rigid/uneven/NL/LCPG, rigid/uneven/NL/LCPG+ROC]
        failure: fell_sideways

  - number: 6
    id: tarsi_uneven_soft
    figure: Fig. 2E
    statement: Fin-ray tarsi raise soft-ball success on uneven ground by up to 80 points (lateral support).
    parts:
      # From NL/LCPG+ROC's 20 %: "up to 80 points better", to 80-100 %.
      - {kind: rise, from: soft/uneven/NL/LCPG+ROC, to: soft/uneven/FL/LCPG+ROC, paper: [0.6, 0.8]}

  - number: 7
    id: rigid_uneven
    figure: Fig. 2E-F
    statement: >-
      Rigid ball on uneven ground: FL/LCPG 0 %, FL/LCPG+ROC 60 %, FL+SM/LCPG+ROC
      80 %; the remaining failures push the ball in place.
    headline: 1
    parts:
      - {kind: rate, condition: rigid/uneven/FL/LCPG, paper: [0, 5]}
      - {kind: rate, condition: rigid/uneven/FL/LCPG+ROC, paper: [3, 5]}
      - {kind: rate, condition: rigid/uneven/FL+SM/LCPG+ROC, paper: [4, 5]}
      - kind: failure_mode
        conditions: [rigid/uneven/FL/LCPG+ROC, rigid/uneven/FL+SM/LCPG+ROC]
        failure: pushed_in_place

  - number: 8
    id: speed_10_20
    figure: Fig. 2C
    statement: The robot rolls the ball at 10-20 cm/s (0.3-0.6 leg lengths/s).
    parts:
      - {kind: speed_range, range_cm_per_s: [10, 20], min_successes: 2}

  - number: 9
    id: wall_parallel
    figure: Fig. 6
    statement: >-
      A ball rolled into a wall turns the robot parallel to it (success 80 %
      soft, 60 % rigid); roll and pitch control act more often at the wall
      than on flat or uneven ground.
    parts:
      - {kind: rate, experiment: wall, condition: soft, paper: [4, 5]}
      - {kind: rate, experiment: wall, condition: rigid, paper: [3, 5]}
      - kind: difference
        what: "roll control activity: at the wall (after the ball met it) - open ground (FL+SM/LCPG+ROC)"
        a: {experiment: figure2, legs: FL+SM, controller: lcpg+roc, metric: roll_activity_percent}
        b: {experiment: wall, metric: roll_activity_after_wall_contact_percent}
        direction: larger
      - kind: difference
        what: "pitch control activity: at the wall (after the ball met it) - open ground (FL+SM/LCPG+ROC)"
        a: {experiment: figure2, legs: FL+SM, controller: lcpg+roc, metric: pitch_activity_percent}
        b: {experiment: wall, metric: pitch_activity_after_wall_contact_percent}
        direction: larger

  - number: 10
    id: more_tripod
    figure: Fig. 1E
    statement: The robot shows more tripod than atypical tripod support.
    parts:
      - kind: difference
        what: tripod - atypical tripod support, % of control steps (every trial)
        a: {metric: atypical_tripod_percent}
        b: {metric: tripod_percent}
        direction: larger

  - number: 11
    id: hind_carry_more
    figure: Fig. 3
    statement: The hind legs carry more vertical force on the ball than the middle legs.
    parts:
      - kind: difference
        what: vertical load on the ball, hind - middle pair (mean over each trial)
        a: {metric: middle_ball_load_n}
        b: {metric: hind_ball_load_n}
        direction: larger
        # Beside it, how often each pair touches the ball at all.
        context: [middle_on_ball_share, hind_on_ball_share]
