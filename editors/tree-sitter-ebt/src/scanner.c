// The look-aheads of grammar/skill.pest that a tree-sitter token cannot express.
//
// pest:  quantity = ${ (number | non_finite) ~ (unit_gap ~ unit)? }
//        vector   = { "[" ~ ... ~ "]" ~ (unit_gap ~ unit)? }   (non-atomic: blanks and comments before the unit)
//        unit_gap = _{ (" " | "\t")* }
//        unit     = @{ unit_factor ~ (("*" | "/") ~ unit_factor)* ~ !(unit_gap ~ ":") }
//        unit_factor = @{ ("µ" | ASCII_ALPHA)+ ~ ("^" ~ "-"? ~ ASCII_DIGIT+)? }
//        access   = ${ ident ~ "[" ~ ident ~ "]" }
//        string   = ${ "\"" ~ string_body ~ "\"" }
//        string_body = @{ (!("\"" | "\\" | "\n") ~ ANY | "\\" ~ ANY)* }
//        COMMENT  = _{ "#" ~ (!"\n" ~ ANY)* }
//        non_finite = @{ ("-" | "+")? ~ (^"nan" | ^"infinity" | ^"inf") ~ !ident_char }
//                     (with a sign only: without one it is a regex token of the grammar)
//
// Comments and strings are here because a generated lexer reads a NUL
// character as the end of the input, while pest's ANY matches it. The scanner
// keeps no state.

#include "tree_sitter/parser.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

enum TokenType {
  QUANTITY_UNIT,
  VECTOR_UNIT,
  ACCESS_OPEN,
  STRING_CONTENT,
  ESCAPE_SEQUENCE,
  COMMENT,
  SIGNED_NON_FINITE,
  ERROR_SENTINEL,
};

void *tree_sitter_ebt_external_scanner_create(void) { return NULL; }

void tree_sitter_ebt_external_scanner_destroy(void *payload) { (void)payload; }

unsigned tree_sitter_ebt_external_scanner_serialize(void *payload, char *buffer) {
  (void)payload;
  (void)buffer;
  return 0;
}

void tree_sitter_ebt_external_scanner_deserialize(void *payload, const char *buffer,
                                                  unsigned length) {
  (void)payload;
  (void)buffer;
  (void)length;
}

static bool is_alpha(int32_t c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

static bool is_digit(int32_t c) { return c >= '0' && c <= '9'; }

static bool is_ident_char(int32_t c) { return is_alpha(c) || is_digit(c) || c == '_'; }

// U+00B5 MICRO SIGN, the only non-ASCII letter of a unit.
static bool is_unit_letter(int32_t c) { return is_alpha(c) || c == 0xB5; }

static void advance(TSLexer *lexer) { lexer->advance(lexer, false); }

// pest's unit_gap: what may stand between a number and its unit, on its line.
static bool is_gap(int32_t c) { return c == ' ' || c == '\t'; }

// One unit_factor at the lookahead, which is a unit letter. The token's end is
// marked after it. Returns whether the lexer stands at that end: false when a
// `^` without digits was read past it (pest backtracks; the unit ends there).
static bool scan_factor(TSLexer *lexer) {
  while (is_unit_letter(lexer->lookahead)) {
    advance(lexer);
  }
  lexer->mark_end(lexer);
  if (lexer->lookahead != '^') {
    return true;
  }
  advance(lexer);
  if (lexer->lookahead == '-') {
    advance(lexer);
  }
  if (!is_digit(lexer->lookahead)) {
    return false;
  }
  while (is_digit(lexer->lookahead)) {
    advance(lexer);
  }
  lexer->mark_end(lexer);
  return true;
}

// A unit at the lookahead, which is a unit letter: after a number (only
// spaces before it) or after a vector's `]` (any blanks or comments before it).
static bool scan_unit(TSLexer *lexer, enum TokenType token) {
  bool at_end = scan_factor(lexer);
  while (at_end && (lexer->lookahead == '*' || lexer->lookahead == '/')) {
    advance(lexer);
    if (!is_unit_letter(lexer->lookahead)) {
      // `N*` without a factor: the unit ends before the `*`, which is not a `:`.
      at_end = false;
      break;
    }
    at_end = scan_factor(lexer);
  }
  if (at_end) {
    // !(unit_gap ~ ":"): a word followed by `:` is the next parameter's name.
    while (is_gap(lexer->lookahead)) {
      advance(lexer);
    }
    if (lexer->lookahead == ':') {
      return false;
    }
  }
  lexer->result_symbol = token;
  return true;
}

// The `[` of `obj[Prop]`, right after the object's identifier: only if an
// identifier and `]` follow at once. Otherwise the `[` opens a vector.
static bool scan_access_open(TSLexer *lexer) {
  if (lexer->lookahead != '[') {
    return false;
  }
  advance(lexer);
  lexer->mark_end(lexer);
  if (!(is_alpha(lexer->lookahead) || lexer->lookahead == '_')) {
    return false;
  }
  while (is_ident_char(lexer->lookahead)) {
    advance(lexer);
  }
  if (lexer->lookahead != ']') {
    return false;
  }
  lexer->result_symbol = ACCESS_OPEN;
  return true;
}

// Inside a string: a run of plain characters, or a backslash and any character.
static bool scan_string_part(TSLexer *lexer, const bool *valid_symbols) {
  if (lexer->lookahead == '\\') {
    advance(lexer);
    if (!valid_symbols[ESCAPE_SEQUENCE] || lexer->eof(lexer)) {
      return false;
    }
    advance(lexer);
    lexer->result_symbol = ESCAPE_SEQUENCE;
    return true;
  }
  if (!valid_symbols[STRING_CONTENT]) {
    return false;
  }
  bool any = false;
  while (!lexer->eof(lexer) && lexer->lookahead != '"' && lexer->lookahead != '\n') {
    if (lexer->lookahead == '\\') {
      break;
    }
    advance(lexer);
    any = true;
  }
  lexer->result_symbol = STRING_CONTENT;
  return any;
}

// `-inf`, `+NaN`, `-Infinity`: a sign and one of the words, in any case, as a whole word.
static bool scan_signed_non_finite(TSLexer *lexer) {
  advance(lexer);
  char word[9];
  unsigned n = 0;
  while (is_ident_char(lexer->lookahead)) {
    if (n < sizeof word) {
      int32_t c = lexer->lookahead;
      word[n] = (char)(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
    n++;
    advance(lexer);
  }
  bool is_word = (n == 3 && memcmp(word, "nan", 3) == 0) ||
                 (n == 3 && memcmp(word, "inf", 3) == 0) ||
                 (n == 8 && memcmp(word, "infinity", 8) == 0);
  lexer->result_symbol = SIGNED_NON_FINITE;
  return is_word;
}

static bool is_blank(int32_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool tree_sitter_ebt_external_scanner_scan(void *payload, TSLexer *lexer,
                                           const bool *valid_symbols) {
  (void)payload;
  // During error recovery every token is valid; only comments are recognised then.
  bool recovering = valid_symbols[ERROR_SENTINEL];
  if (!recovering) {
    if (valid_symbols[STRING_CONTENT] || valid_symbols[ESCAPE_SEQUENCE]) {
      return scan_string_part(lexer, valid_symbols);
    }
    if (valid_symbols[ACCESS_OPEN] && lexer->lookahead == '[') {
      return scan_access_open(lexer);
    }
    bool vector_unit = valid_symbols[VECTOR_UNIT];
    if (vector_unit || valid_symbols[QUANTITY_UNIT]) {
      while (is_gap(lexer->lookahead) || (vector_unit && is_blank(lexer->lookahead))) {
        lexer->advance(lexer, true);
      }
      if (is_unit_letter(lexer->lookahead)) {
        return scan_unit(lexer, vector_unit ? VECTOR_UNIT : QUANTITY_UNIT);
      }
    }
    if (valid_symbols[SIGNED_NON_FINITE]) {
      while (is_blank(lexer->lookahead)) {
        lexer->advance(lexer, true);
      }
      if (lexer->lookahead == '-' || lexer->lookahead == '+') {
        return scan_signed_non_finite(lexer);
      }
    }
  }
  if (!valid_symbols[COMMENT]) {
    return false;
  }
  while (is_blank(lexer->lookahead)) {
    lexer->advance(lexer, true);
  }
  if (lexer->lookahead != '#') {
    return false;
  }
  while (!lexer->eof(lexer) && lexer->lookahead != '\n') {
    advance(lexer);
  }
  lexer->result_symbol = COMMENT;
  return true;
}
