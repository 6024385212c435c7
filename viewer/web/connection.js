// The WebSocket to the viewer server, reopened every second while it is closed.

const RETRY_MS = 1000;

export class Connection {
  // handlers: { open(), close(), message(object), binary(ArrayBuffer) }
  constructor(url, handlers) {
    this.url = url;
    this.handlers = handlers;
    this.socket = null;
    this.open();
  }

  get isOpen() {
    return this.socket?.readyState === WebSocket.OPEN;
  }

  open() {
    const socket = new WebSocket(this.url);
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    socket.addEventListener('open', () => this.handlers.open());
    socket.addEventListener('message', (event) => {
      if (typeof event.data === 'string') {
        let message;
        try {
          message = JSON.parse(event.data);
        } catch {
          console.warn('viewer: ignored a text frame that is not JSON');
          return;
        }
        this.handlers.message(message);
      } else {
        this.handlers.binary(event.data);
      }
    });
    // 'close' also follows a failed attempt, so it alone drives the retries.
    socket.addEventListener('close', () => {
      this.handlers.close();
      setTimeout(() => this.open(), RETRY_MS);
    });
  }

  send(object) {
    if (!this.isOpen) return false;
    this.socket.send(JSON.stringify(object));
    return true;
  }
}
