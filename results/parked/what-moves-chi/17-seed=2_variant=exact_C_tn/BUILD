3fc1e75
