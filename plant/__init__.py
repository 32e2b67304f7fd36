"""Python port of the pneumatic-muscle arm: valves, chambers, McKibben muscles, joint and PD."""
