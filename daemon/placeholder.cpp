// Replaced as the daemon library grows.
