"""The illumination equation's inputs: packed light, material and light-model rows."""
