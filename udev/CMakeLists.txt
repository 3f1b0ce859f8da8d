# The udev rule that grants the service user the touchscreens (installed by a later change).
