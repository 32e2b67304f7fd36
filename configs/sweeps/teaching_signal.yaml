# Teaching signal sent to the inferior olive: the tracking error (angle + velocity, EDLUT form)
# or the PD command itself (feedback-error learning, Kawato 1987).
base: ../ff_pd.yaml
grid:
  teaching.signal: [error, pd_output]
seeds: [0, 1, 2]
