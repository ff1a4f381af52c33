# Cross-component tests
