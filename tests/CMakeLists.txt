# Catch2 tests, added with the code they test.
