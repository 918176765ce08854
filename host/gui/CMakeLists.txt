# adit-gui: the desktop program.
