// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingOutlinePass.h"

#include "vtkHatchingWindowToImageFilter.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

// shader snippets, embedded at build time from glsl/*.glsl
#include "vtkHatchingOutlineCompositeFS.h"
#include "vtkHatchingOutlineEdgeFS.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkHatchingOutlinePass);

namespace
{
// tangent length ratio that tells a depth jump from a crease
constexpr double JumpRatio = 4.0;

vtkTextureObject* NewTexture(vtkOpenGLRenderWindow* renWin)
{
  vtkTextureObject* texture = vtkTextureObject::New();
  texture->SetContext(renWin);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  return texture;
}
}

//------------------------------------------------------------------------------
vtkHatchingOutlinePass::vtkHatchingOutlinePass() = default;

//------------------------------------------------------------------------------
vtkHatchingOutlinePass::~vtkHatchingOutlinePass()
{
  if (this->FrameBufferObject || this->ColorTexture || this->EdgeQuad)
  {
    vtkErrorMacro("ReleaseGraphicsResources() was not called before destruction.");
  }
}

//------------------------------------------------------------------------------
vtkHatchingOutlinePass* vtkHatchingOutlinePass::Install(vtkRenderer* renderer)
{
  if (!renderer)
  {
    vtkGenericWarningMacro("vtkHatchingOutlinePass::Install: no renderer.");
    return nullptr;
  }
  if (auto* existing = vtkHatchingOutlinePass::SafeDownCast(renderer->GetPass()))
  {
    return existing;
  }
  vtkNew<vtkHatchingOutlinePass> pass;
  if (renderer->GetPass())
  {
    pass->SetDelegatePass(renderer->GetPass());
  }
  else
  {
    vtkNew<vtkRenderStepsPass> steps;
    pass->SetDelegatePass(steps);
  }
  renderer->SetPass(pass);
  return pass;
}

//------------------------------------------------------------------------------
double vtkHatchingOutlinePass::GetEffectiveWidth(vtkRenderer* renderer) const
{
  double width = this->Width;
  if (this->ScaleWidthWithMagnification && renderer && renderer->GetVTKWindow())
  {
    int scale[2];
    renderer->GetVTKWindow()->GetTileScale(scale);
    width *= std::max(1, std::max(scale[0], scale[1]));
  }
  // in print export, the stroke units' factor (vtkHatchingWindowToImageFilter)
  return width * vtkHatchingWindowToImageFilter::GetStrokeFactor(renderer);
}

//------------------------------------------------------------------------------
void vtkHatchingOutlinePass::InitializeGraphicsResources(
  vtkOpenGLRenderWindow* renWin, int w, int h)
{
  if (!this->ColorTexture)
  {
    this->ColorTexture = NewTexture(renWin);
    this->ColorTexture->SetFormat(GL_RGBA);
    this->ColorTexture->SetInternalFormat(GL_RGBA8);
    this->ColorTexture->SetDataType(GL_UNSIGNED_BYTE);
    this->ColorTexture->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
  }
  if (!this->EdgeTexture)
  {
    this->EdgeTexture = NewTexture(renWin);
    this->EdgeTexture->SetFormat(GL_RED);
    this->EdgeTexture->SetInternalFormat(GL_R8);
    this->EdgeTexture->SetDataType(GL_UNSIGNED_BYTE);
    this->EdgeTexture->Allocate2D(w, h, 1, VTK_UNSIGNED_CHAR);
  }
  if (!this->DepthTexture)
  {
    this->DepthTexture = NewTexture(renWin);
    this->DepthTexture->AllocateDepth(w, h, vtkTextureObject::Float32);
  }
  if (!this->FrameBufferObject)
  {
    this->FrameBufferObject = vtkOpenGLFramebufferObject::New();
    this->FrameBufferObject->SetContext(renWin);
  }
  this->ColorTexture->Resize(w, h);
  this->EdgeTexture->Resize(w, h);
  this->DepthTexture->Resize(w, h);
}

//------------------------------------------------------------------------------
void vtkHatchingOutlinePass::RenderDelegate(const vtkRenderState* s, int w, int h)
{
  this->PreRender(s);
  vtkOpenGLState* ostate = this->FrameBufferObject->GetContext()->GetState();
  ostate->PushFramebufferBindings();
  this->FrameBufferObject->Bind();
  this->FrameBufferObject->AddColorAttachment(0, this->ColorTexture);
  this->FrameBufferObject->ActivateDrawBuffers(1);
  this->FrameBufferObject->AddDepthAttachment(this->DepthTexture);
  this->FrameBufferObject->StartNonOrtho(w, h);
  // the buffer starts at 0: a renderer's viewport and scissor box (its origin in the
  // window) would clip it
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);

  // transparent black, so a layered (transparent) renderer composites correctly; an
  // opaque renderer clears to its background in its camera pass
  ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);

  // the delegate draws into this frame buffer, from its origin (the camera pass places
  // the viewport at the renderer's origin otherwise)
  vtkRenderState delegateState(s->GetRenderer());
  delegateState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  delegateState.SetRequiredKeys(s->GetRequiredKeys());
  delegateState.SetFrameBuffer(this->FrameBufferObject);
  this->DelegatePass->Render(&delegateState);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();

  this->FrameBufferObject->RemoveColorAttachments(1);
  this->FrameBufferObject->RemoveDepthAttachment();
  ostate->PopFramebufferBindings();
  this->PostRender(s);
}

//------------------------------------------------------------------------------
bool vtkHatchingOutlinePass::RenderEdges(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* renderer, int w, int h)
{
  if (!this->EdgeQuad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl", vtkHatchingOutlineEdgeFS);
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      "  float e = hatchOutlineEdge(texCoord);\n"
      "  gl_FragData[0] = vec4(e, e, e, 1.0);\n");
    this->EdgeQuad = new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->EdgeQuad->Program);
  }
  vtkShaderProgram* program = this->EdgeQuad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the outline edge shader.");
    return false;
  }

  // normalized device -> view coordinates of this (possibly tiled) view
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
  inverse->Invert();
  inverse->Transpose(); // SetUniformMatrix uploads row-major data as GL's column-major

  this->DepthTexture->Activate();
  program->SetUniformi("hatchOutlineDepth", this->DepthTexture->GetTextureUnit());
  program->SetUniformMatrix("hatchOutlineInverseProjection", inverse);
  const float pixel[2] = { 1.0f / w, 1.0f / h };
  program->SetUniform2f("hatchOutlinePixel", pixel);
  program->SetUniformf("hatchOutlineCosCrease",
    static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(this->CreaseAngle))));
  program->SetUniformf("hatchOutlineCreases", this->Creases ? 1.0f : 0.0f);
  program->SetUniformf("hatchOutlineJump", static_cast<float>(JumpRatio));

  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->FrameBufferObject->Bind();
  this->FrameBufferObject->AddColorAttachment(0, this->EdgeTexture);
  this->FrameBufferObject->ActivateDrawBuffers(1);
  this->FrameBufferObject->StartNonOrtho(w, h);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
  this->EdgeQuad->Render();
  this->FrameBufferObject->RemoveColorAttachments(1);
  ostate->PopFramebufferBindings();
  this->DepthTexture->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
bool vtkHatchingOutlinePass::RenderComposite(
  vtkOpenGLRenderWindow* renWin, double width, int w, int h)
{
  // the shader samples a square of this radius: rebuilt only when it changes
  const int radius = static_cast<int>(std::ceil(0.5 * width + 0.5));
  if (this->CompositeQuad && radius != this->CompositeRadius)
  {
    delete this->CompositeQuad;
    this->CompositeQuad = nullptr;
  }
  if (!this->CompositeQuad)
  {
    std::ostringstream dec;
    dec << "#define HATCH_OUTLINE_RADIUS " << radius << "\n" << vtkHatchingOutlineCompositeFS;
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl", dec.str());
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      "  vec4 col = texture(hatchOutlineColor, texCoord);\n"
      "  float c = hatchOutlineCoverage(texCoord);\n"
      "  gl_FragData[0] = vec4(mix(col.rgb, hatchOutlineInk, c), mix(col.a, 1.0, c));\n"
      "  gl_FragDepth = texture(hatchOutlineSceneDepth, texCoord).r;\n");
    this->CompositeQuad = new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
    this->CompositeRadius = radius;
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->CompositeQuad->Program);
  }
  vtkShaderProgram* program = this->CompositeQuad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the outline composite shader.");
    return false;
  }
  this->ColorTexture->Activate();
  this->EdgeTexture->Activate();
  this->DepthTexture->Activate();
  program->SetUniformi("hatchOutlineColor", this->ColorTexture->GetTextureUnit());
  program->SetUniformi("hatchOutlineEdges", this->EdgeTexture->GetTextureUnit());
  program->SetUniformi("hatchOutlineSceneDepth", this->DepthTexture->GetTextureUnit());
  const float texel[2] = { 1.0f / w, 1.0f / h };
  program->SetUniform2f("hatchOutlineTexel", texel);
  program->SetUniformf("hatchOutlineWidth", static_cast<float>(width));
  const float ink[3] = { static_cast<float>(this->Color[0]), static_cast<float>(this->Color[1]),
    static_cast<float>(this->Color[2]) };
  program->SetUniform3f("hatchOutlineInk", ink);
  this->CompositeQuad->Render();
  this->DepthTexture->Deactivate();
  this->EdgeTexture->Deactivate();
  this->ColorTexture->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkHatchingOutlinePass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  vtkRenderer* r = s->GetRenderer();
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(r->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("vtkHatchingOutlinePass needs an OpenGL render window.");
    return;
  }
  if (!this->DelegatePass)
  {
    vtkWarningMacro("vtkHatchingOutlinePass has no delegate pass: nothing is drawn.");
    return;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);

  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
  if (vtkFrameBufferObjectBase* fbo = s->GetFrameBuffer())
  {
    fbo->GetLastSize(w, h);
  }
  else
  {
    r->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  }
  if (w <= 0 || h <= 0)
  {
    return;
  }
  this->InitializeGraphicsResources(renWin, w, h);

  ostate->vtkglViewport(x, y, w, h);
  ostate->vtkglScissor(x, y, w, h);
  this->RenderDelegate(s, w, h);

  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  if (!this->RenderEdges(renWin, r, w, h))
  {
    return;
  }

  // over the renderer's part of the frame buffer: copied for an opaque renderer, blended
  // (premultiplied colour) for a transparent layer
  ostate->vtkglViewport(x, y, w, h);
  ostate->vtkglScissor(x, y, w, h);
  if (r->Transparent())
  {
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  this->RenderComposite(renWin, this->GetEffectiveWidth(r), w, h);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  if (r->Transparent())
  {
    ostate->vtkglBlendFuncSeparate(
      GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
}

//------------------------------------------------------------------------------
void vtkHatchingOutlinePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  delete this->EdgeQuad;
  this->EdgeQuad = nullptr;
  delete this->CompositeQuad;
  this->CompositeQuad = nullptr;
  this->CompositeRadius = -1;
  for (vtkTextureObject** texture :
    { &this->ColorTexture, &this->DepthTexture, &this->EdgeTexture })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(w);
      (*texture)->Delete();
      *texture = nullptr;
    }
  }
  if (this->FrameBufferObject)
  {
    this->FrameBufferObject->ReleaseGraphicsResources(w);
    this->FrameBufferObject->Delete();
    this->FrameBufferObject = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkHatchingOutlinePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Color: " << this->Color[0] << ", " << this->Color[1] << ", " << this->Color[2]
     << "\n";
  os << indent << "Creases: " << (this->Creases ? "On" : "Off") << "\n";
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
  os << indent
     << "ScaleWidthWithMagnification: " << (this->ScaleWidthWithMagnification ? "On" : "Off")
     << "\n";
}
