#include "core/pipeline/option_table.h"

#include <cmath>

namespace triact {

namespace {

using Kind = PipelineOptionField::Kind;

// A field over member `m` of the options (an expression in `o`).
#define TRIACT_FIELD(flag, group, help, kind, lo, hi, m)                                                   \
  PipelineOptionField {                                                                                     \
    flag, group, help, kind, lo, hi, [](const PipelineOptions& o) { return static_cast<double>(o.m); },     \
        [](PipelineOptions& o, double v) {                                                                  \
          o.m = static_cast<decltype(o.m)>(kind == Kind::kDouble ? v : std::round(v));                      \
        }                                                                                                   \
  }

}  // namespace

const std::vector<PipelineOptionField>& pipelineOptionFields() {
  static const std::vector<PipelineOptionField> fields = {
      TRIACT_FIELD("max-frames", "Run", "Process at most this many frames (0: all)", Kind::kInt, 0, 1e6, max_frames),
      TRIACT_FIELD("hand-handover-steps", "Hand",
                   "The hand is handed over to the track on which recognition found a working action in regular "
                   "mode for this many steps in a row (a re-initialisation; 0: off)",
                   Kind::kInt, 0, 10000, hand_handover_steps),
      TRIACT_FIELD("handover-min-distance", "Hand",
                   "... only to a track farther than this from the palm (nearer: a piece of the same arm), mm",
                   Kind::kDouble, 0, 10000, tracker.handover_min_distance_mm),
      TRIACT_FIELD("arrival-handover", "Hand",
                   "... and to a track that first comes this near an action location while the hand looks lost "
                   "(far from every location, stage 3 in safety mode, mostly recognising unknown), mm (0: off)",
                   Kind::kDouble, 0, 1000, arrival_handover_mm),
      TRIACT_FIELD("arrival-handover-far", "Hand",
                   "... the hand looks lost when its track stays farther than this from every action location, mm",
                   Kind::kDouble, 0, 10000, arrival_handover_far_mm),
      TRIACT_FIELD("arrival-handover-max", "Hand", "... to a track at most this far from the hand's, mm", Kind::kDouble,
                   0, 10000, arrival_handover_max_mm),
      TRIACT_FIELD("arrival-handover-steps", "Hand",
                   "... for this many frames in a row (far from every location, in safety mode; unknown in at least "
                   "half of them)",
                   Kind::kInt, 1, 10000, arrival_handover_steps),
      TRIACT_FIELD("cluster-min-change", "Scene flow",
                   "Moving points whose cam0 image changed less than this (times the noise) lie on a still surface "
                   "the flow bled onto: they form no objects (0: off)",
                   Kind::kDouble, 0, 100, sceneflow.cluster_min_change),
      TRIACT_FIELD("flow-finest-scale", "Scene flow",
                   "DIS optical flow's finest pyramid level (-1: the preset's, 2; 1 is finer and 5 ms slower)",
                   Kind::kInt, -1, 4, sceneflow.flow.dis_finest_scale),
      TRIACT_FIELD("ratio-weights", "Tracking",
                   "Image mean shift weights q(bin) by the bin's rarity in the search region (1/0)", Kind::kBool, 0, 1,
                   tracker.mean_shift.ratio_weights),
      TRIACT_FIELD("update-rate", "Tracking", "Target model update rate per step", Kind::kDouble, 0, 1,
                   tracker.model.update_rate),
      TRIACT_FIELD("cluster-pull", "Tracking",
                   "Fraction of the way a track moves to the nearest detected object each step", Kind::kDouble, 0, 1,
                   tracker.cluster_pull),
      TRIACT_FIELD("pull-distance", "Tracking", "A track is pulled only to detected objects within this distance, mm",
                   Kind::kDouble, 0, 1000, tracker.pull_distance_mm),
      TRIACT_FIELD("birth-distance", "Tracking", "A detected object farther than this from every track starts one, mm",
                   Kind::kDouble, 0, 2000, tracker.birth_distance_mm),
      TRIACT_FIELD("merge-distance", "Tracking", "Tracks closer than this merge, mm", Kind::kDouble, 0, 1000,
                   tracker.merge_distance_mm),
      TRIACT_FIELD("hand-sigma", "Hand", "The hand's mean-shift kernel sigma, mm", Kind::kDouble, 1, 500,
                   tracker.hand_sigma_mm),
      TRIACT_FIELD("hand-distal-bias", "Hand",
                   "Preference of the hand's mean shift for the arm's distal end, per sigma", Kind::kDouble, 0, 5,
                   tracker.hand_distal_bias),
      TRIACT_FIELD("hand-appearance", "Hand", "The hand's mean shift weights points by its grey-value model (1/0)",
                   Kind::kBool, 0, 1, tracker.hand_appearance),
      TRIACT_FIELD(
          "hand-track-corrected", "Hand",
          "The hand's track (tracks.csv, stage 3) lies at the palm moved by the wrist model's correction (1/0)",
          Kind::kBool, 0, 1, tracker.hand_track_corrected),
      TRIACT_FIELD("wrist-smoothing", "Hand",
                   "Fraction of the way the wrist model's correction moves to each frame's own (1: no smoothing)",
                   Kind::kDouble, 0.01, 1, tracker.wrist_smoothing),
      TRIACT_FIELD("hand-flow", "Hand", "The palm moves with the scene flow around it before its mean shift (1/0)",
                   Kind::kBool, 0, 1, tracker.hand_flow),
      TRIACT_FIELD("hand-depth-flow", "Hand",
                   "... and in depth with the median change of their depths along the flow (1/0)", Kind::kBool, 0, 1,
                   tracker.hand_depth_flow),
      TRIACT_FIELD("hand-axis-rate", "Hand", "Fraction of the way the hand's axis turns to each frame's measurement",
                   Kind::kDouble, 0.01, 1, tracker.hand_axis_rate),
      TRIACT_FIELD("hand-axis-flip-steps", "Hand",
                   "Steps in a row a measured hand axis must point the other way before the axis turns round",
                   Kind::kInt, 1, 100, tracker.hand_axis_flip_steps),
      TRIACT_FIELD("hand-axis-prior", "Hand",
                   "The wrist lies up and away from cam0 of the palm: a measured hand axis pointing the other way by "
                   "more than this cosine is turned round (negative: off)",
                   Kind::kDouble, -1, 1, tracker.hand_axis_prior),
      TRIACT_FIELD("hand-tip", "Hand",
                   "The palm lies at most this far up the hand's axis from the hand's distal end, mm (0: off)",
                   Kind::kDouble, 0, 500, tracker.hand_tip_mm),
      TRIACT_FIELD("hand-tip-gain", "Hand", "Fraction of the way a palm farther up moves back down per step",
                   Kind::kDouble, 0, 1, tracker.hand_tip_gain),
      TRIACT_FIELD("hand-halo-change", "Hand",
                   "A moving point whose cam0 image changed less than this (times the noise) lies on a still surface "
                   "the flow bled onto: it does not pull the hand (0: off)",
                   Kind::kDouble, 0, 100, tracker.hand_halo_change),
      TRIACT_FIELD("hand-shift-gain", "Hand", "Fraction of the hand's mean-shift correction applied per step",
                   Kind::kDouble, 0, 1, tracker.hand_shift_gain),
      TRIACT_FIELD("hand-flow-gain", "Hand",
                   "The palm's lateral flow step is this many times the flow of the points around it (which reads "
                   "a fast hand short)",
                   Kind::kDouble, 0.1, 5, tracker.hand_flow_gain),
      TRIACT_FIELD("hand-fine-flow", "Hand",
                   "The hand's moving points come from an optical flow of its own at full resolution, 27 ms per "
                   "frame (1/0)",
                   Kind::kBool, 0, 1, tracker.hand_fine_flow),
      TRIACT_FIELD("hand-moving-speed", "Hand", "... by which a point faster than this moves, mm/s", Kind::kDouble, 0,
                   10000, tracker.hand_moving_speed_mm_s),
      TRIACT_FIELD("hand-velocity-sigma", "Hand",
                   "The hand's mean shift weights points by how near their velocity is to the palm's flow, mm/s "
                   "(0: off)",
                   Kind::kDouble, 0, 10000, tracker.hand_velocity_sigma_mm_s),
      TRIACT_FIELD("hand-start-radius", "Hand",
                   "Without hand-min-points moving points within this of the palm, a hand whose own cells still see "
                   "it holds still, mm (0: off)",
                   Kind::kDouble, 0, 1000, tracker.hand_start_radius_mm),
      TRIACT_FIELD("hand-start-settled", "Hand",
                   "... only while its recent mean shifts converged within this of their start, mm", Kind::kDouble, 0,
                   1000, tracker.hand_start_settled_mm),
      TRIACT_FIELD("hand-probe", "Hand",
                   "The hand's mean shift runs again from this far down the hand's axis; the palm goes there when "
                   "that converged further down the hand, mm (0: off)",
                   Kind::kDouble, 0, 1000, tracker.hand_probe_mm),
      TRIACT_FIELD(
          "hand-still-tolerance", "Hand",
          "A hand without moving points holds still while its cells see a surface within this of their depth, mm",
          Kind::kDouble, 1, 500, tracker.hand_still_tolerance_mm),
      TRIACT_FIELD("hand-still-grey-tolerance", "Hand", "... and a grey within this of theirs (0-255)", Kind::kDouble,
                   0.1, 255, tracker.hand_still_grey_tolerance),
      TRIACT_FIELD("hand-still-fraction", "Hand", "... in at least this fraction of its cells (else it has gone)",
                   Kind::kDouble, 0.01, 1, tracker.hand_still_fraction),
      TRIACT_FIELD("hand-max-speed", "Hand", "The hand moves at most this fast, mm/s", Kind::kDouble, 100, 100000,
                   tracker.hand_max_speed_mm_s),
      TRIACT_FIELD("hand-max-depth-speed", "Hand",
                   "A moving point whose depth changed faster than this lies at an outline over the background and "
                   "does not move the hand, mm/s",
                   Kind::kDouble, 100, 100000, tracker.hand_max_depth_speed_mm_s),
      TRIACT_FIELD("hand-max-recede-speed", "Hand",
                   "... and one whose depth grew faster than this (away from cam0: what the hand uncovered), mm/s",
                   Kind::kDouble, 100, 100000, tracker.hand_max_recede_speed_mm_s),
      TRIACT_FIELD("hand-hidden-steps", "Hand",
                   "Steps the hand is unseen (no moving points, not holding still) before it is re-initialised from a "
                   "moving track near it",
                   Kind::kInt, 1, 10000, tracker.max_hand_hidden_steps),
      TRIACT_FIELD("hand-rebirth", "Hand",
                   "A hand unseen (no moving points, not holding still by its own cells) moves to a track born this "
                   "near its palm, mm (0: off)",
                   Kind::kDouble, 0, 10000, tracker.hand_rebirth_mm),
      TRIACT_FIELD("hand-rebirth-steps", "Hand", "... when unseen for this many steps in a row", Kind::kInt, 1, 10000,
                   tracker.hand_rebirth_steps),
      TRIACT_FIELD("particles", "Recognition", "Particles N of the recogniser", Kind::kInt, 1, 100000,
                   recognition.particles),
      TRIACT_FIELD("fresh-particles", "Recognition", "New particles M spread each step", Kind::kInt, 0, 100000,
                   recognition.fresh),
      TRIACT_FIELD("ldt-epsilon", "Recognition", "LDT: points closer than this match, mm", Kind::kDouble, 1, 1000,
                   recognition.epsilon_mm),
      TRIACT_FIELD("unknown-threshold", "Recognition", "Safety mode when the relevant track's p(unknown) is above this",
                   Kind::kDouble, 0, 1, recognition.unknown_threshold),
      TRIACT_FIELD("min-likelihood", "Recognition",
                   "Safety mode when the recognised state matches the relevant track with less likelihood than this",
                   Kind::kDouble, 0, 1, recognition.min_likelihood),
      TRIACT_FIELD("min-class-share", "Recognition",
                   "Safety mode while the recognised class has less than this share of the class likelihoods: the "
                   "system cannot decide (the action is still recognised), and regular mode again only after 2 steps "
                   "in a row that have it (0: off)",
                   Kind::kDouble, 0, 1, recognition.min_class_share),
      TRIACT_FIELD("fresh-weight", "Recognition", "How much the M new particles' likelihood counts", Kind::kDouble, 0,
                   1, recognition.fresh_weight),
      TRIACT_FIELD("fresh-on-working", "Recognition",
                   "This fraction of the M new particles goes to the working hand's track while it is seen",
                   Kind::kDouble, 0, 1, recognition.fresh_on_working),
      TRIACT_FIELD("destination-tolerance", "Recognition",
                   "A transfer may take the hand this much farther from the action it leads to, mm", Kind::kDouble, 0,
                   1000, recognition.destination_tolerance_mm),
      TRIACT_FIELD("destination-softness", "Recognition",
                   "... with a soft edge this wide, mm (0: transfers are not checked for where they lead)",
                   Kind::kDouble, 0, 1000, recognition.destination_softness_mm),
      TRIACT_FIELD("reach-margin", "Recognition",
                   "A working action may be done this much farther from its location than the training's reach, mm",
                   Kind::kDouble, 0, 1000, recognition.reach_margin_mm),
      TRIACT_FIELD("reach-softness", "Recognition",
                   "... with a soft edge this wide, mm (0: actions are not checked for where they are done)",
                   Kind::kDouble, 0, 1000, recognition.reach_softness_mm),
      TRIACT_FIELD("unknown-hand-distance", "Recognition",
                   "While the tracked hand reads as unknown, a track farther than this from it is no evidence for a "
                   "known action, mm (0: off)",
                   Kind::kDouble, 0, 10000, recognition.unknown_hand_mm),
      TRIACT_FIELD("handover-frames", "Recognition",
                   "After stage 2 hands the hand over to a track too young for a full window, that track's window "
                   "is taken once it has this many frames, at its first position before them (0: off)",
                   Kind::kInt, 0, 1000, recognition.handover_frames),
      TRIACT_FIELD("min-interruption", "Recognition",
                   "An interruption (unknown motion) is reported as a segment of its own only when it lasts this long, "
                   "s (shorter: it joins the segment before it; its frames stay in safety mode; 0: off)",
                   Kind::kDouble, 0, 60, recognition.min_interruption_s),
      TRIACT_FIELD("regular-after-other-track", "Recognition",
                   "Steps with evidence before safety mode is left for another track than the working hand's (the "
                   "track of the last working action in regular mode; 2 for that one), while that one is still seen",
                   Kind::kInt, 1, 1000, recognition.regular_after_other_track),
      TRIACT_FIELD("regular-after-lost-track", "Recognition",
                   "... when the working hand's track is gone or has not been seen over a window", Kind::kInt, 1, 1000,
                   recognition.regular_after_lost_track),
      TRIACT_FIELD("confirm-transfer", "Recognition",
                   "A transfer's first this many steps are in safety mode: it cannot yet be told from the way out "
                   "of an interruption (-1: all of it, until the next action; 0: off)",
                   Kind::kInt, -1, 1000, recognition.confirm_transfer_steps),
      TRIACT_FIELD("seed", "Recognition",
                   "Seed of the particle filter's random numbers: one seed, one result; runs with other seeds show how "
                   "much of a figure is chance",
                   Kind::kInt, 0, 2147483647.0, recognition.seed),
  };
  return fields;
}

#undef TRIACT_FIELD

const PipelineOptionField* findPipelineOption(const std::string& flag) {
  for (const auto& f : pipelineOptionFields())
    if (flag == f.flag) return &f;
  return nullptr;
}

}  // namespace triact
