# Writes OUTPUT: a C++ file defining `const char* SYMBOL` holding INPUT's text verbatim.
file(READ "${INPUT}" content)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT}; do not edit.\nnamespace lantern {\nextern const char* const ${SYMBOL};\nconst char* const ${SYMBOL} = R\"lantern_embed(${content})lantern_embed\";\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
