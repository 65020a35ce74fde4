"""Applications built on the library: the `phong` command line."""
