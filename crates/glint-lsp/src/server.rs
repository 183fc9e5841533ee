//! The protocol loop: the documents the editor opens and changes, a compile of each program
//! they belong to after every burst of changes, and the answers to requests. A request's
//! handler runs inside `catch_unwind`: a bug answers that request with an error, and the
//! server goes on.

use std::collections::{BTreeMap, HashMap};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use lsp_server::{Connection, Message, Notification, Request, Response};
use lsp_types as lsp;
use lsp_types::notification::Notification as _;
use lsp_types::request::Request as _;

use crate::analysis::{Analysis, ProgramKey, Workspace};
use crate::convert;
use crate::features;
use crate::fixes;

pub struct Server {
    conn: Connection,
    ws: Workspace,
    /// The last compile of each program.
    cache: HashMap<ProgramKey, Analysis>,
    /// Programs whose compile is out of date (one of its files changed).
    stale: Vec<ProgramKey>,
    /// Files changed since the last publication.
    dirty: Vec<PathBuf>,
    /// Files whose last published diagnostics were not empty.
    published: BTreeMap<PathBuf, bool>,
}

impl std::fmt::Debug for Server {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Server")
            .field("ws", &self.ws)
            .field("programs", &self.cache.len())
            .finish_non_exhaustive()
    }
}

pub fn capabilities() -> lsp::ServerCapabilities {
    lsp::ServerCapabilities {
        text_document_sync: Some(lsp::TextDocumentSyncCapability::Kind(
            lsp::TextDocumentSyncKind::FULL,
        )),
        hover_provider: Some(lsp::HoverProviderCapability::Simple(true)),
        definition_provider: Some(lsp::OneOf::Left(true)),
        references_provider: Some(lsp::OneOf::Left(true)),
        document_symbol_provider: Some(lsp::OneOf::Left(true)),
        code_action_provider: Some(lsp::CodeActionProviderCapability::Simple(true)),
        semantic_tokens_provider: Some(
            lsp::SemanticTokensServerCapabilities::SemanticTokensOptions(
                lsp::SemanticTokensOptions {
                    legend: features::legend(),
                    full: Some(lsp::SemanticTokensFullOptions::Bool(true)),
                    ..lsp::SemanticTokensOptions::default()
                },
            ),
        ),
        ..lsp::ServerCapabilities::default()
    }
}

impl Server {
    pub fn new(conn: Connection, root: Option<PathBuf>) -> Self {
        Server {
            conn,
            ws: Workspace::new(root),
            cache: HashMap::new(),
            stale: Vec::new(),
            dirty: Vec::new(),
            published: BTreeMap::new(),
        }
    }

    /// Serves until the client says `exit` or hangs up.
    ///
    /// # Errors
    /// When the connection to the client fails.
    pub fn run(mut self) -> Result<(), String> {
        while let Ok(msg) = self.conn.receiver.recv() {
            if self.handle(msg)? {
                return Ok(());
            }
            // A burst of changes compiles once: take what is queued first.
            while let Ok(msg) = self.conn.receiver.try_recv() {
                if self.handle(msg)? {
                    return Ok(());
                }
            }
            self.publish()?;
        }
        Ok(())
    }

    /// Handles one message; `true` when the client said `exit`.
    fn handle(&mut self, msg: Message) -> Result<bool, String> {
        match msg {
            Message::Request(req) => {
                // `shutdown`: answered, and the `exit` that follows awaited.
                if self.conn.handle_shutdown(&req).map_err(|e| e.to_string())? {
                    return Ok(true);
                }
                let id = req.id.clone();
                let method = req.method.clone();
                let result = catch_unwind(AssertUnwindSafe(|| self.request(req)));
                let response = match result {
                    Ok(Ok(value)) => Response::new_ok(id, value),
                    Ok(Err(message)) => {
                        Response::new_err(id, lsp_server::ErrorCode::InvalidParams as i32, message)
                    }
                    Err(p) => Response::new_err(
                        id,
                        lsp_server::ErrorCode::InternalError as i32,
                        format!(
                            "internal error in glint while answering {method}: {}",
                            glint_core::errors::panic_message(&*p)
                        ),
                    ),
                };
                self.send(Message::Response(response))?;
            }
            Message::Notification(n) => {
                if n.method == lsp::notification::Exit::METHOD {
                    return Ok(true);
                }
                let _ = catch_unwind(AssertUnwindSafe(|| self.notification(n)));
            }
            Message::Response(_) => {}
        }
        Ok(false)
    }

    fn send(&self, msg: Message) -> Result<(), String> {
        self.conn.sender.send(msg).map_err(|e| e.to_string())
    }

    fn notification(&mut self, n: Notification) {
        use lsp::notification as N;
        match n.method.as_str() {
            N::DidOpenTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp::DidOpenTextDocumentParams>(n.params) {
                    if let Some(path) = convert::path(&p.text_document.uri) {
                        self.ws.open(path.clone(), p.text_document.text);
                        self.changed(path);
                    }
                }
            }
            N::DidChangeTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp::DidChangeTextDocumentParams>(n.params)
                {
                    if let (Some(path), Some(change)) = (
                        convert::path(&p.text_document.uri),
                        p.content_changes.into_iter().last(),
                    ) {
                        // Full synchronization: each change is the whole text.
                        self.ws.open(path.clone(), change.text);
                        self.changed(path);
                    }
                }
            }
            N::DidSaveTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp::DidSaveTextDocumentParams>(n.params) {
                    if let Some(path) = convert::path(&p.text_document.uri) {
                        self.changed(path);
                    }
                }
            }
            N::DidCloseTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lsp::DidCloseTextDocumentParams>(n.params) {
                    if let Some(path) = convert::path(&p.text_document.uri) {
                        self.ws.close(&path);
                        self.changed(path);
                    }
                }
            }
            _ => {}
        }
    }

    /// Marks every compile that read `path` out of date, and `path` for publication.
    fn changed(&mut self, path: PathBuf) {
        let name = path.display().to_string();
        for (k, a) in &self.cache {
            if a.files.iter().any(|(_, f)| f.name == name) && !self.stale.contains(k) {
                self.stale.push(k.clone());
            }
        }
        if !self.dirty.contains(&path) {
            self.dirty.push(path);
        }
    }

    /// The compile of `key`, from the cache or run now.
    fn analysis(&mut self, key: &ProgramKey) -> &Analysis {
        let stale = self.stale.iter().position(|k| k == key);
        if let Some(i) = stale {
            self.stale.swap_remove(i);
        }
        if stale.is_some() || !self.cache.contains_key(key) {
            let mut a = Analysis::run(&self.ws, key);
            if a.compiled.is_none() {
                a.previous = self
                    .cache
                    .remove(key)
                    .and_then(|old| old.compiled.or(old.previous));
            }
            self.cache.insert(key.clone(), a);
        }
        &self.cache[key]
    }

    /// The program a changed file belongs to: its own, or those of the compiles that read it
    /// (an included file).
    fn programs_of(&self, path: &Path) -> Vec<ProgramKey> {
        if let Some(k) = self.ws.program_of(path) {
            return vec![k];
        }
        let name = path.display().to_string();
        let mut out = Vec::new();
        for open in self.ws.open_paths() {
            if let Some(k) = self.ws.program_of(open) {
                let reads = self
                    .cache
                    .get(&k)
                    .is_none_or(|a| a.files.iter().any(|(_, f)| f.name == name));
                // (A compile not yet run may read it: it runs.)
                if reads && !out.contains(&k) {
                    out.push(k);
                }
            }
        }
        out
    }

    /// Compiles the programs of the changed files and publishes every file's diagnostics
    /// (empty lists where there were some before).
    fn publish(&mut self) -> Result<(), String> {
        let dirty = std::mem::take(&mut self.dirty);
        let mut keys: Vec<ProgramKey> = Vec::new();
        for p in &dirty {
            for k in self.programs_of(p) {
                if !keys.contains(&k) {
                    keys.push(k);
                }
            }
        }
        for key in keys {
            let a = self.analysis(&key);
            let mut by_file = convert::diagnostics(a);
            let read: Vec<PathBuf> = a
                .files
                .iter()
                .map(|(_, f)| PathBuf::from(&f.name))
                .collect();
            // A file of this compile that had diagnostics and has none now gets an empty list.
            for path in read {
                if self.published.get(&path) == Some(&true) {
                    by_file.entry(path).or_default();
                }
            }
            for (path, diagnostics) in by_file {
                let nonempty = !diagnostics.is_empty();
                let before = self.published.get(&path).copied().unwrap_or(false);
                if !nonempty && !before && !self.ws.is_open(&path) {
                    continue;
                }
                self.published.insert(path.clone(), nonempty);
                let Some(uri) = convert::uri(&path) else {
                    continue;
                };
                let params = lsp::PublishDiagnosticsParams {
                    uri,
                    diagnostics,
                    version: None,
                };
                self.send(Message::Notification(Notification::new(
                    lsp::notification::PublishDiagnostics::METHOD.into(),
                    params,
                )))?;
            }
        }
        Ok(())
    }

    /// The document at `uri`, its program's compile and its text; `None` for a document that
    /// is neither open nor a readable file of a program.
    fn document(&mut self, uri: &lsp::Uri) -> Option<(PathBuf, String, ProgramKey)> {
        let path = convert::path(uri)?;
        let text = self.ws.text(&path)?;
        let key = self.ws.program_of(&path).or_else(|| {
            // An included file: the first program that reads it.
            self.programs_of(&path).into_iter().next()
        })?;
        Some((path, text, key))
    }

    fn request(&mut self, req: Request) -> Result<serde_json::Value, String> {
        use lsp::request as R;
        fn params<P: serde::de::DeserializeOwned>(req: Request) -> Result<P, String> {
            serde_json::from_value(req.params).map_err(|e| format!("{}: {e}", req.method))
        }
        let json = |v: serde_json::Result<serde_json::Value>| v.map_err(|e| e.to_string());
        match req.method.as_str() {
            R::HoverRequest::METHOD => {
                let p: lsp::HoverParams = params(req)?;
                let pos = p.text_document_position_params;
                let Some((path, text, key)) = self.document(&pos.text_document.uri) else {
                    return Ok(serde_json::Value::Null);
                };
                let at = convert::offset(&text, pos.position);
                let a = self.analysis(&key);
                json(serde_json::to_value(features::hover(a, &path, &text, at)))
            }
            R::GotoDefinition::METHOD => {
                let p: lsp::GotoDefinitionParams = params(req)?;
                let pos = p.text_document_position_params;
                let Some((path, text, key)) = self.document(&pos.text_document.uri) else {
                    return Ok(serde_json::Value::Null);
                };
                let at = convert::offset(&text, pos.position);
                let a = self.analysis(&key);
                let locations = features::definition(a, &path, &text, at);
                json(serde_json::to_value(lsp::GotoDefinitionResponse::Array(
                    locations,
                )))
            }
            R::References::METHOD => {
                let p: lsp::ReferenceParams = params(req)?;
                let pos = p.text_document_position;
                let Some((_, text, key)) = self.document(&pos.text_document.uri) else {
                    return Ok(serde_json::Value::Null);
                };
                let at = convert::offset(&text, pos.position);
                let a = self.analysis(&key);
                json(serde_json::to_value(features::references(a, &text, at)))
            }
            R::DocumentSymbolRequest::METHOD => {
                let p: lsp::DocumentSymbolParams = params(req)?;
                let Some(path) = convert::path(&p.text_document.uri) else {
                    return Ok(serde_json::Value::Null);
                };
                let Some(text) = self.ws.text(&path) else {
                    return Ok(serde_json::Value::Null);
                };
                json(serde_json::to_value(lsp::DocumentSymbolResponse::Nested(
                    features::document_symbols(&text),
                )))
            }
            R::SemanticTokensFullRequest::METHOD => {
                let p: lsp::SemanticTokensParams = params(req)?;
                let Some(text) = convert::path(&p.text_document.uri).and_then(|p| self.ws.text(&p))
                else {
                    return Ok(serde_json::Value::Null);
                };
                json(serde_json::to_value(lsp::SemanticTokens {
                    result_id: None,
                    data: features::semantic_tokens(&text),
                }))
            }
            R::CodeActionRequest::METHOD => {
                let p: lsp::CodeActionParams = params(req)?;
                let uri = p.text_document.uri.clone();
                let Some((path, text, key)) = self.document(&uri) else {
                    return Ok(serde_json::Value::Null);
                };
                let (from, to) = (
                    convert::offset(&text, p.range.start),
                    convert::offset(&text, p.range.end),
                );
                let a = self.analysis(&key);
                let actions = code_actions(a, &path, &text, &uri, from, to);
                json(serde_json::to_value(actions))
            }
            _ => Err(format!("glint does not answer {}", req.method)),
        }
    }
}

/// The fixes of the warnings in `path` whose span meets `from..to`.
fn code_actions(
    a: &Analysis,
    path: &Path,
    text: &str,
    uri: &lsp::Uri,
    from: usize,
    to: usize,
) -> Vec<lsp::CodeActionOrCommand> {
    let Some(file) = a.file_of(path) else {
        return Vec::new();
    };
    let stage = a.stage_of(file);
    let converted = convert::diagnostics(a);
    let mut out = Vec::new();
    for d in &a.diagnostics {
        let Some(span) = d.primary_span().filter(|s| s.file == file) else {
            continue;
        };
        let (start, end) = (span.start as usize, span.end as usize);
        if end < from || start > to {
            continue;
        }
        let Some(fix) = fixes::fix(d, text, start, end, stage) else {
            continue;
        };
        let edits: Vec<lsp::TextEdit> = fix
            .edits
            .iter()
            .map(|e| lsp::TextEdit::new(convert::range(text, e.start, e.end), e.text.clone()))
            .collect();
        let range = convert::range(text, start, end);
        let diagnostic = converted
            .get(path)
            .and_then(|ds| {
                ds.iter().find(|x| {
                    x.range == range
                        && x.code == Some(lsp::NumberOrString::String(d.code.to_string()))
                })
            })
            .cloned();
        out.push(lsp::CodeActionOrCommand::CodeAction(lsp::CodeAction {
            title: format!("{} ({})", fix.title, d.code),
            kind: Some(lsp::CodeActionKind::QUICKFIX),
            diagnostics: diagnostic.map(|d| vec![d]),
            edit: Some(lsp::WorkspaceEdit {
                changes: Some(std::collections::HashMap::from([(uri.clone(), edits)])),
                ..lsp::WorkspaceEdit::default()
            }),
            is_preferred: Some(true),
            ..lsp::CodeAction::default()
        }));
    }
    out
}

/// Serves on stdin and stdout.
///
/// # Errors
/// When the client does not initialize or the connection fails.
pub fn run_stdio() -> Result<(), String> {
    let (conn, io) = Connection::stdio();
    serve(conn)?;
    io.join().map_err(|e| e.to_string())
}

/// Initializes with the client on `conn` and serves it until it exits.
///
/// # Errors
/// When the client does not initialize or the connection fails.
pub fn serve(conn: Connection) -> Result<(), String> {
    let caps = serde_json::to_value(capabilities()).map_err(|e| e.to_string())?;
    let init = conn.initialize(caps).map_err(|e| e.to_string())?;
    let params: lsp::InitializeParams = serde_json::from_value(init).unwrap_or_default();
    #[allow(deprecated)] // root_uri: the one field every client sends
    let root = params
        .workspace_folders
        .as_ref()
        .and_then(|f| f.first())
        .map(|f| f.uri.clone())
        .or(params.root_uri.clone())
        .and_then(|u| convert::path(&u));
    Server::new(conn, root).run()
}
