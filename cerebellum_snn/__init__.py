"""Spiking cerebellum built on BindsNET.

Importing this package does not import torch or BindsNET (config validation must stay fast);
the network modules import them when they are imported themselves.
"""
