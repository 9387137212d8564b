/**
 * @file The ebt skill language for tree-sitter: a mirror of grammar/skill.pest.
 *
 * grammar/skill.pest is the reference; every rule below names the pest rule it
 * mirrors. Where pest is atomic (`@` or `$`: no blanks or comments inside),
 * this grammar uses one token or `token.immediate`. Some places need a
 * look-ahead that a tree-sitter token cannot express, and generated lexers
 * cannot read a NUL character, which pest's ANY accepts in comments and
 * strings; src/scanner.c handles:
 *   - a quantity's unit: only spaces and tabs before it (the same line), and
 *     not followed by those and `:` (then the word is the next parameter's name);
 *   - a vector's unit: the same, but after any blanks and comments (pest's
 *     implicit whitespace between `]` and the unit);
 *   - the `[` of `obj[Prop]`: only when `ident]` follows at once, so that
 *     `x[1, 2, 3]` stays an identifier followed by a vector, as in pest;
 *   - `-inf`, `+NaN`: a sign and a non-finite word only as a whole word
 *     (`-infx` is nothing), where `-5` and `->` start the same way;
 *   - comments, and the text and escapes of strings.
 * The tests in tests/agreement compare this grammar with pest on every skill
 * text of the repository, on every one-character edit of some, and on random
 * texts. The one input they cannot agree on is a byte-order mark at byte 0,
 * which the tree-sitter runtime skips before any lexer runs.
 */

/// <reference types="tree-sitter-cli/dsl" />
// @ts-check

// pest: ident = @{ (ASCII_ALPHA | "_") ~ ident_char* }
const IDENT = /[A-Za-z_][A-Za-z0-9_]*/;

/**
 * `{ (item ~ ","?)* }`: items separated by blanks or commas.
 * @param {RuleOrLiteral} item
 */
function blankOrCommaList(item) {
  return repeat(seq(item, optional(',')));
}

module.exports = grammar({
  name: 'ebt',

  // pest: WHITESPACE = " " | "\n" | "\t" | "\r"; COMMENT = "#" ~ (!"\n" ~ ANY)*
  extras: $ => [/[ \t\n\r]/, $.comment],

  externals: $ => [
    $._quantity_unit,
    $._vector_unit,
    $._access_open,
    $.string_content,
    $.escape_sequence,
    $.comment,
    $._signed_non_finite,
    // Never produced: valid only during error recovery, where the scanner stays out.
    $._error_sentinel,
  ],

  // Keywords are words: `pressure` is an identifier, not `pre` + `ssure`.
  word: $ => $.identifier,

  rules: {
    // pest: step, repeated by the loader until EOI.
    source_file: $ => repeat($._item),

    // pest: item = use_decl | library_decl | skill | primitive
    _item: $ => choice($.use_declaration, $.library_declaration, $.skill, $.primitive),

    // pest: use_decl = { kw_use ~ string }
    use_declaration: $ => seq('use', field('path', $.string)),

    // pest: library_decl = { kw_library }
    library_declaration: _ => 'library',

    // pest: skill = { kw_skill ~ name ~ (":" ~ skill_type)? ~ body }
    skill: $ => seq('skill', ...declaration($)),

    // pest: primitive = { kw_primitive ~ name ~ (":" ~ skill_type)? ~ body }
    primitive: $ => seq('primitive', ...declaration($)),

    // pest: body = { "{" ~ field* ~ "}" }
    body: $ => seq('{', repeat($._field), '}'),

    // pest: field = params | pre | post | processor | children | exec
    _field: $ => choice($.params, $.pre, $.post, $.processor, $.children, $.exec),

    // pest: params = { kw_params ~ "{" ~ (param ~ ","?)* ~ "}" }
    params: $ => seq('params', '{', blankOrCommaList($.param), '}'),

    // pest: param = { ident ~ ":" ~ (value | object_type) }
    param: $ => seq(
      field('name', alias($.identifier, $.param_name)),
      ':',
      field('value', choice($._value, $.object_type)),
    ),

    // pest: object_type = { ident ~ ("(" ~ string ~ ")")? }
    object_type: $ => seq(
      field('type', alias($.identifier, $.type_name)),
      optional(seq('(', field('label', $.string), ')')),
    ),

    // pest: pre = { kw_pre ~ conditions }
    pre: $ => seq('pre', $._conditions),

    // pest: post = { kw_post ~ conditions }
    post: $ => seq('post', $._conditions),

    // pest: conditions = { "{" ~ (condition ~ ","?)* ~ "}" }
    _conditions: $ => seq('{', blankOrCommaList($.condition), '}'),

    // pest: condition = { negation* ~ ident ~ "(" ~ (cond_arg ~ ","?)* ~ ")" }
    condition: $ => seq(
      repeat($.negation),
      field('name', $.identifier),
      field('arguments', $.condition_arguments),
    ),

    condition_arguments: $ => seq('(', blankOrCommaList($._cond_arg), ')'),

    // pest: negation = @{ "not" ~ !ident_char }
    negation: _ => 'not',

    // pest: cond_arg = comparator | value | access | ident
    _cond_arg: $ => choice($.comparator, $._value, $.access, $.identifier),

    // pest: comparator = @{ "<=" | ">=" | "!=" | "=" | "<" | ">" }
    comparator: _ => token(choice('<=', '>=', '!=', '=', '<', '>')),

    // pest: access = ${ ident ~ "[" ~ ident ~ "]" }
    access: $ => seq(
      field('object', $.identifier),
      alias($._access_open, '['),
      field('property', alias(token.immediate(IDENT), $.property)),
      token.immediate(']'),
    ),

    // pest: processor = { kw_processor ~ ":" ~ proc_expr }
    processor: $ => seq('processor', ':', field('expression', $.processor_expression)),

    // pest: proc_expr = { proc_name ~ ("(" ~ (proc_arg ~ ","?)* ~ ")")? }
    processor_expression: $ => seq(
      field('name', $.processor_name),
      optional(field('arguments', $.processor_arguments)),
    ),

    processor_arguments: $ => seq('(', blankOrCommaList($._proc_arg), ')'),

    // pest: proc_name = @{ "->*" | "->" | "?*" | "?" | ident ~ "*"? }
    // The name is the word token, so that `nan` in `NoFail(nan)` is a quantity, as in pest.
    processor_name: $ => choice(
      '->*',
      '->',
      '?*',
      '?',
      seq($.identifier, optional(token.immediate('*'))),
    ),

    // pest: proc_arg = quantity | proc_expr
    _proc_arg: $ => choice($.quantity, $.processor_expression),

    // pest: children = { kw_children ~ "{" ~ (call ~ ","?)* ~ "}" }
    children: $ => seq('children', '{', blankOrCommaList($.call), '}'),

    // pest: exec = { kw_exec ~ ":" ~ call }
    exec: $ => seq('exec', ':', $.call),

    // pest: call = { ident ~ ("(" ~ (arg ~ ("," ~ arg)* ~ ","?)? ~ ")")? }
    call: $ => seq(field('name', $.identifier), optional(field('arguments', $.arguments))),

    arguments: $ => seq(
      '(',
      optional(seq($.arg, repeat(seq(',', $.arg)), optional(','))),
      ')',
    ),

    // pest: arg = { (arg_name ~ ":")? ~ (value | ident) }
    arg: $ => seq(
      optional(seq(field('name', $.arg_name), ':')),
      field('value', choice($._value, $.identifier)),
    ),

    // pest: arg_name = @{ ident ~ ("." ~ (ident | ASCII_DIGIT+))? }
    // `true`, `false` and `nan` are idents to pest here: `Foo(true: 1)` parses.
    arg_name: $ => seq(
      field('parameter', choice(
        $.identifier,
        alias('true', $.identifier),
        alias('false', $.identifier),
        alias($.non_finite, $.identifier),
      )),
      optional(seq(
        token.immediate('.'),
        field('axis', alias(token.immediate(choice(IDENT, /[0-9]+/)), $.axis)),
      )),
    ),

    // pest: value = { &value_start ~ (quantity | vector | string | boolean) }
    // (value_start, a look at the first character, only spares pest tries)
    _value: $ => choice($.boolean, $.vector, $.quantity, $.string),

    // pest: quantity = ${ (number | non_finite) ~ (unit_gap ~ unit)? }, unit_gap = (" " | "\t")*
    quantity: $ => seq(
      choice($.number, $.non_finite, alias($._signed_non_finite, $.non_finite)),
      optional(alias($._quantity_unit, $.unit)),
    ),

    // pest: vector = { "[" ~ (quantity ~ ("," ~ quantity)*)? ~ ","? ~ "]" ~ (unit_gap ~ unit)? }
    vector: $ => seq(
      '[',
      optional(seq($.quantity, repeat(seq(',', $.quantity)))),
      optional(','),
      ']',
      optional(alias($._vector_unit, $.unit)),
    ),

    // pest: number = @{ ("-" | "+")? ~ ASCII_DIGIT+ ~ ("." ~ ASCII_DIGIT+)? ~ (^"e" ~ ("-" | "+")? ~ ASCII_DIGIT+)? }
    number: _ => token(/[-+]?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?/),

    // pest: non_finite = @{ ("-" | "+")? ~ (^"nan" | ^"infinity" | ^"inf") ~ !ident_char }
    // Without a sign it is a keyword (a whole word, in any case); with one, the scanner's.
    non_finite: _ => /[nN][aA][nN]|[iI][nN][fF]([iI][nN][iI][tT][yY])?/,

    // pest: string = ${ "\"" ~ string_body ~ "\"" }
    //       string_body = @{ (!("\"" | "\\" | "\n") ~ ANY | "\\" ~ ANY)* }
    // string_content is a run of plain characters, escape_sequence a backslash and
    // any character (the checker, not the grammar, knows \n \t \" \\).
    string: $ => seq(
      '"',
      repeat(choice($.string_content, $.escape_sequence)),
      token.immediate('"'),
    ),

    // pest: boolean = @{ ("true" | "false") ~ !ident_char }
    boolean: _ => choice('true', 'false'),

    // pest: ident
    identifier: _ => IDENT,
  },
});

/**
 * `name ~ (":" ~ skill_type)? ~ body`, shared by skills and primitives.
 * @param {GrammarSymbols<string>} $
 */
function declaration($) {
  return [
    field('name', alias($.identifier, $.name)),
    optional(seq(':', field('type', alias($.identifier, $.skill_type)))),
    field('body', $.body),
  ];
}
