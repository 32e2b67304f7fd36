# The generalize_mixed protocol on the model of configs/protocols/generalize_pk800.yaml (1,000
# granule cells, fields 1.5 spacings wide, the trained-span clip, 400 Purkinje-olive-DCN pairs),
# with the decoder's lag left in, or taken out by a preview equal to the decoder filter's time
# constant (a first-order low-pass delays a slow signal by its tau): filter 100 ms with no preview
# or 100 ms of preview, and a 50 ms filter with 50 ms of preview. Seeds 0-4. Does the SNN alone,
# once its lag is compensated and it is trained on several references, follow the held-out ones
# as well as PD alone (docs/protocols.md, "Generalisation after mixed training")? Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_lag --wide --markdown --by feedforward_preview_ms,cerebellum.decoding.filter_tau_ms
#   (every seed: docs/yardsticks/protocol_generalize_mixed_lag.txt)
name: protocol_generalize_mixed_lag
base: ../protocols/generalize_mixed.yaml
set:
  cerebellum.sizes.gr: 1000
  cerebellum.encoding.rf_width: 1.5
  feedforward_clip: trained
  cerebellum.sizes.pk: 800
  cerebellum.sizes.io: 800
  cerebellum.sizes.dcn: 800
grid:
  lag:
    - {feedforward_preview_ms: 0.0, cerebellum.decoding.filter_tau_ms: 100.0}
    - {feedforward_preview_ms: 100.0, cerebellum.decoding.filter_tau_ms: 100.0}
    - {feedforward_preview_ms: 50.0, cerebellum.decoding.filter_tau_ms: 50.0}
seeds: [0, 1, 2, 3, 4]
