# The generalize protocol with the adaptive filter on its linear basis, the filter bank of Dean,
# Porrill et al. (basis: filters: the normalised desired angle and velocity, raw and through
# first-order low-passes), beside the shipped Gaussian basis (rbf), seeds 0-4 (the filter draws no
# random numbers: the seeds must agree). docs/protocols.md, "The yardstick on a linear basis". Then
#   python -m experiments.protocol_report runs/protocol_generalize_filter_bank --by adaptive_filter.basis --wide --markdown
#   (every seed: docs/yardsticks/protocol_generalize_filter_bank.txt)
name: protocol_generalize_filter_bank
base: ../protocols/generalize.yaml
set:
  feedforward: adaptive_filter
grid:
  adaptive_filter.basis: [rbf, filters]
seeds: [0, 1, 2, 3, 4]
