# Render engine interface, OpenGL backend and mock backend (see gui).
