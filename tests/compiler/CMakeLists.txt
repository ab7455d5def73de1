# Compiler tests.
