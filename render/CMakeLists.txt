# OSMesa renderer (the only code that includes GL/OSMesa headers).
