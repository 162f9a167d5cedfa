// optics analytic checks (placeholder)
