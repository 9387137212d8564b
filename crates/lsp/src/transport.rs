//! Where messages come from and go to: a byte stream framed by `Content-Length`
//! headers (standard input and output, or memory), or the channels of an
//! `lsp_server::Connection`. A broken frame is answered, not fatal: the server
//! reads on from the next header.

use std::io::{self, BufRead, Read, Write};

use lsp_server::{Connection, ErrorCode, Message};

use crate::ServerError;
use crate::jsonrpc::{Incoming, Outgoing, UnidentifiedReply, error, incoming};

/// The longest header line read; a longer one is a broken frame.
const MAX_HEADER_LINE: u64 = 8 * 1024;
/// The largest message body read into memory; a larger one is skipped and refused.
const MAX_BODY: usize = 256 * 1024 * 1024;

pub(crate) trait Transport {
    /// The next message, or `None` at the end of the input.
    fn receive(&mut self) -> Result<Option<Incoming>, ServerError>;
    fn send(&mut self, out: Outgoing) -> Result<(), ServerError>;
}

/// A framed byte stream.
pub(crate) struct Stream<R, W> {
    input: R,
    output: W,
}

impl<R: BufRead, W: Write> Stream<R, W> {
    pub(crate) fn new(input: R, output: W) -> Self {
        Stream { input, output }
    }

    /// The body's length from the headers up to the empty line, `Ok(None)` at
    /// the end of the input, `Err` with the reason for a frame without one.
    fn header(&mut self) -> io::Result<Option<Result<usize, String>>> {
        let mut length = None;
        let mut broken = None;
        let mut line = Vec::new();
        loop {
            line.clear();
            let read = (&mut self.input)
                .take(MAX_HEADER_LINE)
                .read_until(b'\n', &mut line)?;
            if read == 0 {
                return Ok(None);
            }
            let text = String::from_utf8_lossy(&line);
            let text = text.trim_end_matches(['\r', '\n']);
            if text.is_empty() {
                break;
            }
            match text.split_once(':') {
                Some((name, value)) if name.trim().eq_ignore_ascii_case("Content-Length") => {
                    match value.trim().parse::<usize>() {
                        Ok(n) => length = Some(n),
                        Err(_) => broken = Some(format!("a Content-Length of {value:?}")),
                    }
                }
                Some(_) => {}
                None => broken = Some(format!("a header line {text:?}")),
            }
        }
        Ok(Some(match (broken, length) {
            (Some(why), _) => Err(why),
            (None, Some(n)) => Ok(n),
            (None, None) => Err("no Content-Length header".into()),
        }))
    }

    /// The body of `len` bytes, `None` when the input ends first.
    fn body(&mut self, len: usize) -> io::Result<Option<Vec<u8>>> {
        let mut body = Vec::new();
        (&mut self.input).take(len as u64).read_to_end(&mut body)?;
        Ok((body.len() == len).then_some(body))
    }

    fn write(&mut self, out: &Outgoing) -> io::Result<()> {
        match out {
            Outgoing::Message(m) => m.write(&mut self.output)?,
            Outgoing::Unidentified(e) => {
                let text = serde_json::to_string(&UnidentifiedReply::new(e))?;
                write!(self.output, "Content-Length: {}\r\n\r\n{text}", text.len())?;
            }
        }
        self.output.flush()
    }
}

impl<R: BufRead, W: Write> Transport for Stream<R, W> {
    fn receive(&mut self) -> Result<Option<Incoming>, ServerError> {
        let broken = |why: String| {
            Ok(Some(Incoming::Unidentified(error(
                ErrorCode::ParseError,
                format!("a broken message frame: {why}"),
            ))))
        };
        let len = match self.header().map_err(ServerError::Io)? {
            None => return Ok(None),
            Some(Err(why)) => return broken(why),
            Some(Ok(len)) => len,
        };
        if len > MAX_BODY {
            let skipped = io::copy(&mut (&mut self.input).take(len as u64), &mut io::sink())
                .map_err(ServerError::Io)?;
            if skipped < len as u64 {
                return Ok(None);
            }
            return broken(format!("{len} bytes, more than the {MAX_BODY} read"));
        }
        Ok(self
            .body(len)
            .map_err(ServerError::Io)?
            .map(|b| incoming(&b)))
    }

    fn send(&mut self, out: Outgoing) -> Result<(), ServerError> {
        self.write(&out).map_err(ServerError::Io)
    }
}

/// The channels of a connection (a client in the same process): the messages
/// arrive parsed, so none is broken.
pub(crate) struct Channels<'c>(pub(crate) &'c Connection);

impl Transport for Channels<'_> {
    fn receive(&mut self) -> Result<Option<Incoming>, ServerError> {
        Ok(self.0.receiver.recv().ok().map(|m| match m {
            Message::Request(r) => Incoming::Request(r),
            Message::Notification(n) => Incoming::Notification(n),
            Message::Response(_) => Incoming::Response,
        }))
    }

    fn send(&mut self, out: Outgoing) -> Result<(), ServerError> {
        match out {
            Outgoing::Message(m) => self.0.sender.send(m)?,
            // A parsed message always has its id.
            Outgoing::Unidentified(_) => {}
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn receive_all(input: &[u8]) -> Vec<Option<i32>> {
        let mut s = Stream::new(input, Vec::new());
        let mut codes = Vec::new();
        while let Ok(Some(m)) = s.receive() {
            codes.push(match m {
                Incoming::Unidentified(e) => Some(e.code),
                _ => None,
            });
        }
        codes
    }

    #[test]
    fn frames_are_read_and_a_broken_one_is_answered() {
        let ok = b"Content-Length: 17\r\n\r\n{\"method\":\"exit\"}";
        assert_eq!(receive_all(ok), [None]);
        // Other headers are ignored; a bare newline ends a header line too.
        assert_eq!(
            receive_all(b"Content-Type: x\nContent-Length:17\n\n{\"method\":\"exit\"}"),
            [None]
        );
        assert_eq!(receive_all(b"Content-Length: x\r\n\r\n"), [Some(-32700)]);
        assert_eq!(receive_all(b"\r\n"), [Some(-32700)]);
        // A body cut short by the end of the input is not answered.
        assert_eq!(receive_all(b"Content-Length: 99\r\n\r\n{}"), []);
        assert_eq!(receive_all(b"Content-Length: 99999999999999\r\n\r\n{}"), []);
    }
}
