//! Numbers in a description: arithmetic of literals and `pi`, and an optional `deg`.
//!
//! ```text
//! expr   := term (('+' | '-') term)*
//! term   := unary (('*' | '/') unary)*
//! unary  := ('-' | '+') unary | atom
//! atom   := number ['deg'] | 'pi' | '(' expr ')'
//! number := digits ['.' digits] [('e' | 'E') ['+' | '-'] digits]     (`_` between digits)
//! ```
//!
//! The macro passes the text of a value's tokens (`2 * pi / 3`, `30deg`, `30 deg`); a robot
//! file passes a TOML string (`"2 * pi / 3"`, `"30 deg"`). `deg` multiplies the number before
//! it by `pi / 180`; any other suffix (`2.0f64`, `5mm`) is an error, never ignored, and so is
//! any result or intermediate value that is not finite (`1e400`, `pi / 0`).

/// The value of an expression, and whether it used `deg` (so only angles may accept it).
///
/// ```
/// let q = cc_description::expr::evaluate("30 deg").unwrap();
/// assert!((q.value - std::f64::consts::FRAC_PI_6).abs() < 1e-15 && q.degrees);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// The value (radians where `deg` was used).
    pub value: f64,
    /// `true` when a `deg` appeared.
    pub degrees: bool,
}

/// Deepest nesting of parentheses and signs accepted (keeps the parser's stack small).
const MAX_DEPTH: usize = 64;
/// Longest expression accepted (characters).
const MAX_LENGTH: usize = 1000;

/// Evaluates an expression; the error says what is wrong (one line).
///
/// ```
/// use cc_description::expr::evaluate;
/// assert_eq!(evaluate("2 * (1 + 2) / 4").unwrap().value, 1.5);
/// assert_eq!(evaluate("-pi / 2").unwrap().value, -std::f64::consts::FRAC_PI_2);
/// assert!(evaluate("2.0f64").unwrap_err().contains("suffix"));
/// assert!(evaluate("1e400").unwrap_err().contains("too large"));
/// assert!(evaluate("pi / 0").unwrap_err().contains("division by zero"));
/// ```
pub fn evaluate(text: &str) -> Result<Quantity, String> {
    if text.len() > MAX_LENGTH {
        return Err(format!("an expression may have at most {MAX_LENGTH} characters, this one has {}", text.len()));
    }
    let tokens = lex(text)?;
    if tokens.is_empty() {
        return Err("expected a number, such as `480.0`, `-0.5`, `pi / 2` or `30 deg`".into());
    }
    let mut p = Parser { tokens, at: 0, degrees: false, depth: 0 };
    let value = p.expr()?;
    if p.at < p.tokens.len() {
        return Err(format!("unexpected `{}` in `{}`", p.tokens[p.at].text(), text.trim()));
    }
    if !value.is_finite() {
        return Err(format!("`{}` is not a finite number", text.trim()));
    }
    Ok(Quantity { value, degrees: p.degrees })
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Number(f64, String),
    Word(String),
    Symbol(char),
}

impl Token {
    fn text(&self) -> String {
        match self {
            Token::Number(_, t) | Token::Word(t) => t.clone(),
            Token::Symbol(c) => c.to_string(),
        }
    }
}

fn lex(text: &str) -> Result<Vec<Token>, String> {
    let chars: Vec<char> = text.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)) {
            let start = i;
            let digits = |i: &mut usize| {
                while *i < chars.len() && (chars[*i].is_ascii_digit() || chars[*i] == '_') {
                    *i += 1;
                }
            };
            digits(&mut i);
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                digits(&mut i);
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let sign = usize::from(chars.get(i + 1).is_some_and(|c| *c == '+' || *c == '-'));
                if chars.get(i + 1 + sign).is_some_and(char::is_ascii_digit) {
                    i += 1 + sign;
                    digits(&mut i);
                }
            }
            let literal: String = chars[start..i].iter().collect();
            let clean: String = literal.chars().filter(|c| *c != '_').collect();
            let value: f64 = clean.parse().map_err(|_| format!("`{literal}` is not a number"))?;
            if !value.is_finite() {
                return Err(format!("`{literal}` is too large for a 64-bit float"));
            }
            tokens.push(Token::Number(value, literal));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            tokens.push(Token::Word(chars[start..i].iter().collect()));
        } else if "+-*/()".contains(c) {
            tokens.push(Token::Symbol(c));
            i += 1;
        } else {
            return Err(format!("unexpected `{c}`: numbers may use + - * / ( ) and `pi`"));
        }
    }
    Ok(tokens)
}

struct Parser {
    tokens: Vec<Token>,
    at: usize,
    degrees: bool,
    depth: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.at)
    }

    fn symbol(&mut self, s: char) -> bool {
        if self.peek() == Some(&Token::Symbol(s)) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn finite(value: f64, what: &str) -> Result<f64, String> {
        if value.is_finite() { Ok(value) } else { Err(format!("{what} overflows a 64-bit float")) }
    }

    fn expr(&mut self) -> Result<f64, String> {
        let mut v = self.term()?;
        loop {
            if self.symbol('+') {
                v = Self::finite(v + self.term()?, "a sum")?;
            } else if self.symbol('-') {
                v = Self::finite(v - self.term()?, "a difference")?;
            } else {
                return Ok(v);
            }
        }
    }

    fn term(&mut self) -> Result<f64, String> {
        let mut v = self.unary()?;
        loop {
            if self.symbol('*') {
                v = Self::finite(v * self.unary()?, "a product")?;
            } else if self.symbol('/') {
                let d = self.unary()?;
                if d == 0.0 {
                    return Err("division by zero".into());
                }
                v = Self::finite(v / d, "a quotient")?;
            } else {
                return Ok(v);
            }
        }
    }

    fn unary(&mut self) -> Result<f64, String> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(format!("an expression may nest at most {MAX_DEPTH} levels"));
        }
        let v = if self.symbol('-') {
            -self.unary()?
        } else if self.symbol('+') {
            self.unary()?
        } else {
            self.atom()?
        };
        self.depth -= 1;
        Ok(v)
    }

    fn atom(&mut self) -> Result<f64, String> {
        match self.peek().cloned() {
            Some(Token::Number(v, _)) => {
                self.at += 1;
                if let Some(Token::Word(w)) = self.peek().cloned() {
                    if w != "deg" {
                        return Err(format!(
                            "unknown suffix `{w}`: a number may carry only `deg` (degrees); lengths are in mm, angles in rad"
                        ));
                    }
                    self.at += 1;
                    self.degrees = true;
                    return Ok(v * std::f64::consts::PI / 180.0);
                }
                Ok(v)
            }
            Some(Token::Word(w)) if w == "pi" => {
                self.at += 1;
                Ok(std::f64::consts::PI)
            }
            Some(Token::Word(w)) => {
                Err(format!("unknown name `{w}` in a number: only `pi` and a `deg` after a number are allowed"))
            }
            Some(Token::Symbol('(')) => {
                self.at += 1;
                let v = self.expr()?;
                if !self.symbol(')') {
                    return Err("missing `)`".into());
                }
                Ok(v)
            }
            Some(t) => Err(format!("expected a number, found `{}`", t.text())),
            None => Err("the expression ends too early".into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::evaluate;
    use std::f64::consts::PI;

    #[test]
    fn arithmetic_and_units() {
        let v = |s: &str| evaluate(s).unwrap().value;
        assert_eq!(v("480.0"), 480.0);
        assert_eq!(v("1_000"), 1000.0);
        assert_eq!(v("2 * pi / 3"), 2.0 * PI / 3.0);
        assert_eq!(v("4 * pi / 3"), 4.0 * PI / 3.0);
        assert_eq!(v("- pi"), -PI);
        assert_eq!(v("(pi) / 2"), PI / 2.0);
        assert_eq!(v("30deg"), 30.0 * PI / 180.0);
        assert_eq!(v("1.5e2"), 150.0);
        assert_eq!(v("2 - 3 - 4"), -5.0);
        assert_eq!(v("8 / 4 / 2"), 1.0);
        assert!(!evaluate("1.0").unwrap().degrees);
    }

    #[test]
    fn errors_say_what_is_wrong() {
        for (text, needle) in [
            ("", "expected a number"),
            ("5mm", "unknown suffix `mm`"),
            ("2.0f64", "unknown suffix `f64`"),
            ("1e400", "too large"),
            ("1e300 * 1e300", "overflows"),
            ("pi / 0", "division by zero"),
            ("(1 + 2", "missing `)`"),
            ("1 + ", "ends too early"),
            ("tau", "unknown name `tau`"),
            ("1 2", "unexpected `2`"),
            ("1 % 2", "unexpected `%`"),
        ] {
            let e = evaluate(text).unwrap_err();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
        assert!(evaluate(&"-".repeat(200)).unwrap_err().contains("nest"));
        assert!(evaluate(&"1".repeat(2000)).unwrap_err().contains("at most"));
    }
}
