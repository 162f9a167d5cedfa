// grating extras tests (placeholder)
