sequences:
  demo:
    { {a: b}: 1 }: {drift_pct: 1.0, tolerance_pct: 0.5}
