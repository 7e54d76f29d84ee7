/* Negative control for the lint tier: clang-format and clang-tidy must both
 * reject this file (a missing brace, an else after return, misformatted). */
int lint_negative(int x);
int lint_negative(int x) { if (x) return 1; else return 2; }
