# Placeholder: the SQLite library lands with issue 4.
