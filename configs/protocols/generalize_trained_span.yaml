# The generalize protocol on the wide-field granule code of generalize_wide_fields.yaml (sizes.gr
# 1,000, rf_width 1.5), with the learner's state inputs clipped to the span of the trained sine
# (feedforward_clip: trained, which writes cerebellum.encoding.angle_clip_rad / velocity_clip_rad_s
# and the adaptive filter's: here +-20 deg = +-0.349 rad and 2 pi 0.5 Hz x 0.349 rad = +-1.097 rad/s).
# The mossy fibres' centres still span the default range (+-0.5 rad, +-1.5 rad/s), so inside the
# trained span the code is generalize_wide_fields.yaml's; beyond it a movement drives the cells
# trained at the span's edge instead of cells that never learned (which keep their initial weights
# and give nothing). Train on another reference (--set trajectory....) and the clip follows it.
# docs/protocols.md, "Clipping the code at the trained span";
# configs/sweeps/protocol_generalize_trained_span.yaml runs seeds 0-4.
base: generalize_wide_fields.yaml
set:
  feedforward_clip: trained
