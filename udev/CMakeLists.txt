# The udev rule that grants the service user the touchscreens; cmake/packaging.cmake installs it.
