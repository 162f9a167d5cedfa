// coherence analytic checks (placeholder)
