"""API tokens: list, create (the secret is returned once), revoke. Admin only (see POLICY)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, HTTPException, Path, Request, status
from pydantic import BaseModel, ConfigDict, Field

from controlcore.errors import UnknownNameError
from server.tokens import TOKEN_NAME, Role, TokenError, TokenInfo, TokenStore

router = APIRouter(prefix="/tokens", tags=["tokens"])


class TokenCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(pattern=TOKEN_NAME, description="unique name, e.g. the client's")
    role: Role = Field(description="viewer < operator < engineer < admin")


class TokenCreated(TokenInfo):
    token: str = Field(description="the bearer secret; shown only this once")


def _store(request: Request) -> TokenStore:
    store: TokenStore = request.app.state.tokens
    return store


@router.get("")
def list_tokens(request: Request) -> list[TokenInfo]:
    return _store(request).list()


@router.post("", status_code=status.HTTP_201_CREATED)
def create_token(body: TokenCreate, request: Request) -> TokenCreated:
    """A new token; 409 if the name is taken."""
    try:
        info, secret = _store(request).create(body.name, body.role)
    except TokenError as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
    return TokenCreated(**info.model_dump(), token=secret)


@router.delete("/{name}", status_code=status.HTTP_204_NO_CONTENT)
def revoke_token(name: Annotated[str, Path(pattern=TOKEN_NAME)], request: Request) -> None:
    """Revoke a token at once; 404 if unknown, 409 for the last admin token."""
    try:
        _store(request).revoke(name)
    except UnknownNameError as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, str(exc)) from exc
    except TokenError as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
