"""The trusted computations behind the public modules, one module for each.

``thandle._kernels.euler`` holds the kernels of :mod:`thandle.euler`, and so on. A public
function checks its arguments once (with :mod:`thandle._validation`) and calls a kernel
here; a module that needs another module's computation on arguments it has already
checked calls the kernel too, by its plain name. The kernels trust their arguments and
check nothing.
"""

__all__: list[str] = []  # internal; not part of the public API
