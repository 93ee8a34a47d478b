// Owns the one UI state of the page: read it, change part of it, hear about changes.
import { type UiState } from './uiState';

export type Listener = (state: UiState, previous: UiState) => void;

export class Store {
  private listeners = new Set<Listener>();
  constructor(private state: UiState) {}

  get(): UiState { return this.state; }

  // Replaces the top-level fields given; listeners hear the new and the previous state.
  set(patch: Partial<UiState>): void {
    const previous = this.state;
    this.state = { ...previous, ...patch };
    for (const listener of this.listeners) listener(this.state, previous);
  }

  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
