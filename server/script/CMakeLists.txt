sot_library(sot_script
  SOURCES
    src/interpreter.cc src/script_error.cc src/builtins.cc src/line_lexer.cc src/completion.cc
    src/shown_text.cc
  PUBLIC_LIBS Sot::sot_graph)
