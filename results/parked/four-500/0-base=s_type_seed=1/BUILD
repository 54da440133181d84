101edb8
