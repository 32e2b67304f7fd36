# PD alone on the main job's arm with tip payloads from 0 to 0.3 kg (0.125 kg doubles the link's
# inertia, configs/protocols/payload.yaml), and the nominal and 0.125 kg arms integrated with 40
# substeps instead of 10 (the limit cycle is the model's, not the integrator's). Read it with
#   python -m experiments.run scripts/payload_limit_cycle.yaml --out /tmp/lc
#   PYTHONPATH=. python scripts/limit_cycle.py /tmp/lc/payload_limit_cycle-*
# (docs/protocols.md, "Payload adaptation": why no feed-forward learner reaches 0.2 of PD there).
name: payload_limit_cycle
seed: 0
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
phases:
  - {name: pd_0g,         controller: pd, plant: {arm: {payload_mass_kg: 0.0}}}
  - {name: pd_25g,        controller: pd, plant: {arm: {payload_mass_kg: 0.025}}}
  - {name: pd_50g,        controller: pd, plant: {arm: {payload_mass_kg: 0.05}}}
  - {name: pd_75g,        controller: pd, plant: {arm: {payload_mass_kg: 0.075}}}
  - {name: pd_100g,       controller: pd, plant: {arm: {payload_mass_kg: 0.1}}}
  - {name: pd_125g,       controller: pd, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: pd_150g,       controller: pd, plant: {arm: {payload_mass_kg: 0.15}}}
  - {name: pd_200g,       controller: pd, plant: {arm: {payload_mass_kg: 0.2}}}
  - {name: pd_250g,       controller: pd, plant: {arm: {payload_mass_kg: 0.25}}}
  - {name: pd_300g,       controller: pd, plant: {arm: {payload_mass_kg: 0.3}}}
  - {name: pd_0g_sub40,   controller: pd, plant: {arm: {payload_mass_kg: 0.0}, integrator: {substeps: 40}}}
  - {name: pd_125g_sub40, controller: pd, plant: {arm: {payload_mass_kg: 0.125}, integrator: {substeps: 40}}}
