// spectrum analytic checks (placeholder)
