"""Helpers the tests share: independent readers, GPU probes, twin and reference checks."""
