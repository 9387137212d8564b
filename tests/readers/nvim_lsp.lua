-- Neovim's own LSP client against `ebt lsp`: open the buffer given on the
-- command line, wait for the server's diagnostics, ask for a hover, and write
-- what the client received to $EBT_NVIM_OUT. Neovim 0.7 API (Debian bookworm).
local out = assert(io.open(os.getenv("EBT_NVIM_OUT"), "w"))
local function finish(code)
  out:close()
  vim.cmd(code == 0 and "qall!" or "cquit! " .. code)
end

local buf = vim.api.nvim_get_current_buf()
local client = vim.lsp.start_client({
  name = "ebt",
  cmd = { os.getenv("EBT_BIN"), "lsp" },
  root_dir = vim.fn.getcwd(),
  on_exit = function(code) out:write("exit " .. code .. "\n") end,
})
if not client then
  out:write("error: the client did not start\n")
  return finish(3)
end
vim.lsp.buf_attach_client(buf, client)

local ok = vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 50)
if not ok then
  out:write("error: no diagnostics within 20 s\n")
  return finish(4)
end
for _, d in ipairs(vim.diagnostic.get(buf)) do
  -- lnum and col are 0-based; the code rides in user_data.lsp.
  local code = d.user_data and d.user_data.lsp and d.user_data.lsp.code or d.code or "?"
  out:write(string.format("diagnostic %d:%d %s %s\n", d.lnum, d.col, code, (d.message:gsub("\n.*", ""))))
end

local params = vim.lsp.util.make_position_params()
params.position = { line = tonumber(os.getenv("EBT_HOVER_LINE")), character = tonumber(os.getenv("EBT_HOVER_COL")) }
local replies = vim.lsp.buf_request_sync(buf, "textDocument/hover", params, 10000)
for _, r in pairs(replies or {}) do
  if r.result and r.result.contents then
    out:write("hover " .. (r.result.contents.value:gsub("\n", " ")) .. "\n")
  end
end
vim.lsp.stop_client(client)
vim.wait(5000, function() return vim.lsp.client_is_stopped(client) end, 50)
finish(0)
