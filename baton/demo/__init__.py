"""The paper's experiments as data, and the demo that runs them."""
